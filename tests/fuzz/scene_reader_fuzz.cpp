// libFuzzer target on the scene reader (scripts/fuzz.sh builds and runs it).
//
// The input is scene text; lines "#set KEY=VALUE" (YAML comments, so the text still reads
// the same) are also passed as --set overrides, so the override path is fuzzed too.
// Acceptable outcomes: a SceneDef, or crater::InputError. Anything else escaping the reader
// (a yaml-cpp exception, std::out_of_range, ...) is a bug and aborts, so libFuzzer reports
// it with the input. An accepted scene must also survive the writer: writeScene, read
// back, gives an equal SceneDef (a second path through the reader).
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <regex>
#include <string>
#include <string_view>
#include <vector>

#include "core/errors.hpp"
#include "scene/scene_reader.hpp"

namespace {

std::vector<std::string> overridesIn(std::string_view text) {
  constexpr std::string_view kMarker = "#set ";
  std::vector<std::string> overrides;
  std::size_t start = 0;
  while (start < text.size()) {
    std::size_t end = text.find('\n', start);
    if (end == std::string_view::npos) end = text.size();
    const std::string_view line = text.substr(start, end - start);
    if (line.starts_with(kMarker)) overrides.emplace_back(line.substr(kMarker.size()));
    start = end + 1;
  }
  return overrides;
}

[[noreturn]] void fail(const char* what, const std::string& detail) {
  std::fprintf(stderr, "scene_reader_fuzz: %s: %s\n", what, detail.c_str());
  std::abort();
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  const std::vector<std::string> overrides = overridesIn(text);
  crater::SceneDef scene;
  try {
    scene = crater::parseScene(text, "fuzz.yaml", overrides);
  } catch (const crater::InputError& e) {
    // parseScene's last-resort net for yaml-cpp exceptions the reader did not guard: the
    // user gets no key and no allowed values, so reaching it is a finding too.
    static const std::regex kNet(R"(^fuzz\.yaml(:[0-9]+:[0-9]+)?: cannot read the scene: )");
    const std::string message = e.what();
    if (std::regex_search(message, kNet)) {
      fail("an unguarded yaml-cpp exception reached the reader's last-resort net", message);
    }
    return 0;  // the reader's answer to bad input
  } catch (const std::exception& e) {
    fail("an exception other than InputError escaped parseScene", e.what());
  } catch (...) {
    fail("a non-std exception escaped parseScene", "(no message)");
  }
  std::string written;
  try {
    written = crater::writeScene(scene);
    const crater::SceneDef back = crater::parseScene(written, "fuzz.yaml");
    if (!(back == scene)) fail("writeScene then parseScene changed the scene", written);
  } catch (const std::exception& e) {
    fail("an accepted scene did not read back from writeScene", std::string(e.what()) + "\n" +
                                                                    written);
  }
  return 0;
}
