#include "scene/yaml_documents.hpp"

#include <yaml-cpp/depthguard.h>
#include <yaml-cpp/eventhandler.h>

#include <sstream>
#include <vector>

#include "core/errors.hpp"
#include "scene/yaml_node_reader.hpp"

namespace crater {

namespace {

/// Records where each document starts and where its first node is; builds nothing.
class DocumentMarks : public YAML::EventHandler {
 public:
  YAML::Mark start;                    ///< of the latest document
  std::vector<YAML::Mark> first_node;  ///< per document, the mark of its root node

  void OnDocumentStart(const YAML::Mark& mark) override {
    start = mark;
    root_seen_ = false;
  }
  void OnDocumentEnd() override {}
  void OnNull(const YAML::Mark& mark, YAML::anchor_t) override { node(mark); }
  void OnAlias(const YAML::Mark& mark, YAML::anchor_t) override { node(mark); }
  void OnScalar(const YAML::Mark& mark, const std::string&, YAML::anchor_t,
                const std::string&) override {
    node(mark);
  }
  void OnSequenceStart(const YAML::Mark& mark, const std::string&, YAML::anchor_t,
                       YAML::EmitterStyle::value) override {
    node(mark);
  }
  void OnSequenceEnd() override {}
  void OnMapStart(const YAML::Mark& mark, const std::string&, YAML::anchor_t,
                  YAML::EmitterStyle::value) override {
    node(mark);
  }
  void OnMapEnd() override {}

 private:
  void node(const YAML::Mark& mark) {
    if (!root_seen_) first_node.push_back(mark);
    root_seen_ = true;
  }
  bool root_seen_ = false;
};

/// The character at `mark`, for a message ("','").
std::string tokenAt(const std::string& text, const YAML::Mark& mark) {
  if (mark.pos < 0 || static_cast<std::size_t>(mark.pos) >= text.size()) return "end of text";
  // Appended, not "'" + substr(...): GCC 12 warns -Wrestrict, falsely, on that operator+.
  std::string token(1, '\'');
  token += text[static_cast<std::size_t>(mark.pos)];
  token += '\'';
  return token;
}

}  // namespace

YAML::Node loadSingleDocument(const std::string& text, const SceneSource& source) {
  try {
    // Count the documents first, stopping where the parser makes no progress: each
    // document must start past the one before (LoadAll has no such guard).
    std::istringstream stream(text);
    YAML::Parser parser(stream);
    DocumentMarks marks;
    int previous_start = -1;
    while (parser.HandleNextDocument(marks)) {
      if (marks.start.pos <= previous_start) {
        throw InputError(source.at(marks.start) + ": YAML syntax error: unexpected " +
                         tokenAt(text, marks.start) +
                         " (a ',' belongs between the entries of a [list] or {map})");
      }
      previous_start = marks.start.pos;
    }
    if (marks.first_node.size() > 1) {
      throw InputError(source.at(marks.first_node[1]) + ": a scene is one YAML document, got " +
                       std::to_string(marks.first_node.size()) + " (remove the second '---')");
    }
    return YAML::Load(text);
  } catch (const YAML::DeepRecursion& e) {
    // yaml-cpp's own message here is "bad file".
    throw InputError(source.at(e.mark) + ": YAML syntax error: nested more than " +
                     std::to_string(e.depth() - 1) +
                     " levels deep; a scene nests a few levels ([lists] inside {maps})");
  } catch (const YAML::ParserException& e) {
    throw InputError(source.at(e.mark) + ": YAML syntax error: " + e.msg);
  }
}

}  // namespace crater
