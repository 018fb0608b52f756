// The viewer's reading of request parameters: every malformed, absurd or out-of-range value
// is refused with a 4xx and a message naming the parameter; good values come through exact.
#include <gtest/gtest.h>

#include <limits>
#include <map>
#include <string>

#include "view/frame_request.hpp"
#include "view/query_params.hpp"
#include "view/request_error.hpp"

namespace crater {
namespace {

QueryParams query(std::map<std::string, std::string> values) { return QueryParams(std::move(values)); }

/// The status of the RequestError `parse` throws, with the message checked to name `word`;
/// 0 when it throws none.
template <class Parse>
int refusal(Parse parse, const std::string& word) {
  try {
    parse();
  } catch (const RequestError& e) {
    EXPECT_NE(std::string(e.what()).find(word), std::string::npos) << e.what();
    return e.status();
  }
  return 0;
}

TEST(ViewNumbers, IntegersAreWholeDecimalNumbersOnly) {
  EXPECT_EQ(parseInteger("42"), 42);
  EXPECT_EQ(parseInteger("-7"), -7);
  for (const char* bad : {"", " 4", "4 ", "4.0", "0x10", "1e3", "12abc", "+-1",
                          "99999999999999999999999"}) {
    EXPECT_FALSE(parseInteger(bad).has_value()) << bad;
  }
}

TEST(ViewNumbers, NumbersAreFiniteDecimalsOnly) {
  EXPECT_DOUBLE_EQ(*parseNumber("2.5e-3"), 2.5e-3);
  EXPECT_DOUBLE_EQ(*parseNumber("-0.04"), -0.04);
  for (const char* bad : {"", "nan", "inf", "-inf", "1e999", "0x1p3", "1,5", "1.2.3", "e", "3m"}) {
    EXPECT_FALSE(parseNumber(bad).has_value()) << bad;
  }
}

TEST(ViewFrameRequest, ReadsEveryParameter) {
  const FrameRequest r = parseFrameRequest(
      query({{"state", "7"}, {"width", "1280"}, {"height", "720"}, {"colour", "speed"},
             {"colormap", "magma"}, {"range", "0,2.5"}, {"chains", "1"},
             {"window", "0.01,0.02,0.05,0.04"}}),
      10);
  EXPECT_EQ(r.state, 7);
  EXPECT_EQ(r.width, 1280);
  EXPECT_EQ(r.height, 720);
  EXPECT_EQ(r.colour, "speed");
  EXPECT_EQ(r.colormap, "magma");
  ASSERT_TRUE(r.range.has_value());
  EXPECT_DOUBLE_EQ(r.range->second, 2.5);
  EXPECT_TRUE(r.force_chains);
  ASSERT_TRUE(r.window.has_value());
  EXPECT_DOUBLE_EQ((*r.window)[2], 0.05);
  const RenderSettings s = frameSettings(r);
  EXPECT_EQ(s.camera.mode, Camera::Mode::kWindow);
  EXPECT_DOUBLE_EQ(s.camera.y1, 0.04);
  EXPECT_FALSE(s.overlay.colour_bar);  // the page draws it: the viewport is the whole picture
}

TEST(ViewFrameRequest, DefaultsShowTheAutoWindow) {
  const FrameRequest r = parseFrameRequest(query({{"state", "0"}}), 1);
  EXPECT_FALSE(r.window.has_value());
  EXPECT_EQ(frameSettings(r).camera.mode, Camera::Mode::kAuto);
  EXPECT_EQ(r.colour, "force");
}

TEST(ViewFrameRequest, RefusesBadRequests) {
  auto frame = [](std::map<std::string, std::string> values, int states = 5) {
    return [values, states] { parseFrameRequest(QueryParams(values), states); };
  };
  EXPECT_EQ(refusal(frame({{"state", "5"}}), "no stored state 5"), 404);
  EXPECT_EQ(refusal(frame({{"state", "-1"}}), "state"), 400);
  EXPECT_EQ(refusal(frame({{"state", "0"}}, 0), "no stored states"), 404);
  EXPECT_EQ(refusal(frame({}), "missing parameter 'state'"), 400);
  EXPECT_EQ(refusal(frame({{"state", "one"}}), "expected an integer"), 400);
  EXPECT_EQ(refusal(frame({{"state", "1"}, {"width", "100000"}, {"height", "100000"}}), "width"), 400);
  EXPECT_EQ(refusal(frame({{"state", "1"}, {"width", "0"}, {"height", "0"}}), "width"), 400);
  EXPECT_EQ(refusal(frame({{"state", "1"}, {"height", "-3"}}), "height"), 400);
  EXPECT_EQ(refusal(frame({{"state", "1"}, {"width", "12.5"}}), "width"), 400);
  EXPECT_EQ(refusal(frame({{"state", "1"}, {"colour", "pink"}}), "force, speed"), 400);
  EXPECT_EQ(refusal(frame({{"state", "1"}, {"colormap", "jet"}}), "viridis"), 400);
  EXPECT_EQ(refusal(frame({{"state", "1"}, {"range", "1,0"}}), "upper end"), 400);
  EXPECT_EQ(refusal(frame({{"state", "1"}, {"range", "0,nan"}}), "range"), 400);
  EXPECT_EQ(refusal(frame({{"state", "1"}, {"range", "0,1,2"}}), "range"), 400);
  EXPECT_EQ(refusal(frame({{"state", "1"}, {"chains", "maybe"}}), "chains"), 400);
  EXPECT_EQ(refusal(frame({{"state", "1"}, {"window", "0,0,1"}}), "window"), 400);
  EXPECT_EQ(refusal(frame({{"state", "1"}, {"window", "0,0,0,1"}}), "x1 > x0"), 400);
  EXPECT_EQ(refusal(frame({{"state", "1"}, {"window", "1,1,0,0"}}), "x1 > x0"), 400);
  EXPECT_EQ(refusal(frame({{"state", "1"}, {"window", "0,0,1e9,1e9"}}), "1e4"), 400);
  EXPECT_EQ(refusal(frame({{"state", "1"}, {"window", "0,0,1,"}}), "window"), 400);
}

TEST(ViewPickRequest, PointOrId) {
  const PickRequest point = parsePickRequest(query({{"state", "2"}, {"x", "0.01"}, {"y", "-2e-3"}}), 3);
  EXPECT_FALSE(point.id.has_value());
  EXPECT_DOUBLE_EQ(point.y, -2e-3);
  const PickRequest body = parsePickRequest(query({{"state", "2"}, {"id", "17"}}), 3);
  EXPECT_EQ(body.id, 17u);
  EXPECT_EQ(refusal([] { parsePickRequest(QueryParams({{"state", "0"}, {"x", "1"}}), 1); }, "'y'"), 400);
  EXPECT_EQ(refusal([] { parsePickRequest(QueryParams({{"state", "0"}, {"x", "inf"}, {"y", "0"}}), 1); },
                    "finite"), 400);
  EXPECT_EQ(refusal([] { parsePickRequest(QueryParams({{"state", "0"}, {"id", "-4"}}), 1); }, "id"), 400);
}

TEST(ViewMovieRequest, EvenSizesAndAnOrderedRange) {
  const MovieRequest m = parseMovieRequest(
      query({{"state", "0"}, {"first", "2"}, {"last", "9"}, {"width", "641"}, {"height", "361"},
             {"fps", "24"}}),
      10);
  EXPECT_EQ(m.look.width, 640);
  EXPECT_EQ(m.look.height, 360);
  EXPECT_EQ(m.first, 2);
  EXPECT_EQ(m.last, 9);
  EXPECT_DOUBLE_EQ(m.fps, 24.0);
  auto movie = [](std::map<std::string, std::string> values) {
    return [values] { parseMovieRequest(QueryParams(values), 10); };
  };
  EXPECT_EQ(parseMovieRequest(query({{"first", "3"}, {"last", "4"}}), 10).look.state, 3);
  EXPECT_EQ(refusal(movie({{"state", "0"}, {"first", "5"}, {"last", "2"}}), "before first"), 400);
  EXPECT_EQ(refusal(movie({{"last", "2"}}), "missing parameter 'first'"), 400);
  EXPECT_EQ(refusal(movie({{"state", "0"}, {"first", "0"}, {"last", "10"}}), "no stored state 10"), 404);
  EXPECT_EQ(refusal(movie({{"state", "0"}, {"first", "0"}, {"last", "1"}, {"width", "4000"}}), "movie"), 400);
  EXPECT_EQ(refusal(movie({{"state", "0"}, {"first", "0"}, {"last", "1"}, {"fps", "0"}}), "fps"), 400);
}

TEST(ViewRunFiles, OnlyTheNamedFewWithNoPath) {
  EXPECT_EQ(checkedRunFileName("summary.json"), "summary.json");
  EXPECT_EQ(checkedRunFileName("trajectory.csv"), "trajectory.csv");
  for (const char* bad : {"../summary.json", "/etc/passwd", "states/state_00000.bin", "",
                          "summary.json/..", "..", "./scene.yaml", "final_state.csv"}) {
    EXPECT_EQ(refusal([bad] { checkedRunFileName(bad); }, "no run file"), 404) << bad;
  }
}

}  // namespace
}  // namespace crater
