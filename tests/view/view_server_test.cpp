// The viewer's HTTP server for real, on a free port of 127.0.0.1: a frame comes back as a PNG
// of the asked size whose pixels sit where the reported view says the disks are; a click at a
// disk's centre names it; and bad requests (unknown state, absurd sizes, malformed numbers,
// paths out of the run folder, unknown routes) get a 4xx with a message while the server
// keeps answering.
#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include <nlohmann/json.hpp>

#include "core/errors.hpp"
#include "io/state_store.hpp"
#include "render/png_io.hpp"
#include "support/test_support.hpp"
#include "view/frame_service.hpp"
#include "view/run_reader.hpp"
#include "view/view_api.hpp"
#include "view/view_server.hpp"
// Last: <resolv.h>, which httplib includes, defines _res, a name Eigen uses.
#include <httplib.h>

namespace crater {
namespace {

namespace fs = std::filesystem;

void addDisk(Snapshot& s, std::uint32_t id, double x, double y, double r) {
  s.id.push_back(id);
  s.kind.push_back(BodyKind::kGrain);
  s.x.push_back(x);
  s.y.push_back(y);
  s.vx.push_back(0.5f);
  s.vy.push_back(0.0f);
  s.omega.push_back(0.0f);
  s.angle.push_back(0.0f);
  s.radius.push_back(static_cast<float>(r));
  s.contact_force.push_back(0.1f * static_cast<float>(id));
}

/// A 40 x 30 mm box with 3 mm disks in a row on the floor, the row shifted by `shift` [m].
Snapshot row(double time, double shift) {
  Snapshot s;
  s.time = time;
  s.box_width = 0.04;
  s.box_height = 0.03;
  s.wall_left = s.wall_right = s.wall_bottom = true;
  s.thickness = 1.5e-3;
  s.kn = 2.5e6;
  for (std::uint32_t k = 0; k < 5; ++k) addDisk(s, 10 + k, 0.006 + 0.007 * k + shift, 0.003, 0.003);
  return s;
}

class ViewServerTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = test::freshDirectory("view_server") / "run";
    fs::create_directories(dir_ / "states");
    writeState(statePath(dir_, 0), row(0.0, 0.0));
    writeState(statePath(dir_, 1), row(1e-3, 0.002));
    test::writeFile(dir_ / "trajectory.csv", "t,x,y,vx,vy,omega,fx,fy,torque\n0,0.02,0.02,0,-1,0,0,0,0\n");
    test::writeFile(dir_.parent_path() / "secret.txt", "outside the run folder\n");
    run_ = std::make_unique<RunReader>(dir_);
    frames_ = std::make_unique<FrameService>(*run_);
    api_ = std::make_unique<ViewApi>(*run_, *frames_, nullptr);
    server_ = std::make_unique<ViewServer>(*api_);
    port_ = server_->bind("127.0.0.1", 0);
    thread_ = std::thread([this] { server_->serve(); });
    client_ = std::make_unique<httplib::Client>("127.0.0.1", port_);
    client_->set_read_timeout(60, 0);
  }
  void TearDown() override {
    server_->stop();
    thread_.join();
  }

  fs::path dir_;
  std::unique_ptr<RunReader> run_;
  std::unique_ptr<FrameService> frames_;
  std::unique_ptr<ViewApi> api_;
  std::unique_ptr<ViewServer> server_;
  int port_ = 0;
  std::thread thread_;
  std::unique_ptr<httplib::Client> client_;
};

std::vector<double> splitNumbers(const std::string& text) {
  std::vector<double> values;
  std::stringstream in(text);
  std::string item;
  while (std::getline(in, item, ',')) values.push_back(std::stod(item));
  return values;
}

TEST_F(ViewServerTest, FrameIsAPngOfTheAskedSizeWithDisksWhereTheViewSays) {
  const auto res = client_->Get("/api/frame?state=1&width=320&height=200&colour=size");
  ASSERT_TRUE(res);
  ASSERT_EQ(res->status, 200) << res->body;
  EXPECT_EQ(res->get_header_value("Content-Type"), "image/png");
  const fs::path png = dir_.parent_path() / "frame.png";
  test::writeFile(png, res->body);
  const Image image = readPng(png);
  EXPECT_EQ(image.width, 320);
  EXPECT_EQ(image.height, 200);
  EXPECT_NEAR(std::stod(res->get_header_value("X-Crater-Time")), 1e-3, 1e-12);
  const std::vector<double> view = splitNumbers(res->get_header_value("X-Crater-View"));
  ASSERT_EQ(view.size(), 3u);
  auto pixelOf = [&](double x, double y) {
    return image.pixel(static_cast<int>(160 + (x - view[0]) * view[2]),
                       static_cast<int>(100 - (y - view[1]) * view[2]));
  };
  const Snapshot s = row(1e-3, 0.002);
  for (std::size_t k = 0; k < s.size(); ++k) {
    const auto centre = pixelOf(s.x[k], s.y[k]);
    EXPECT_FALSE(centre[0] > 250 && centre[1] > 250 && centre[2] > 250) << "disk " << k;
  }
  // Above the disks, in the splash room the auto window keeps: background.
  const auto empty = pixelOf(0.02, 0.011);
  EXPECT_GT(empty[0] + empty[1] + empty[2], 3 * 250);
  // The box's upper half is sky the auto window leaves out (state 0's disks reach 6 mm up).
  EXPECT_LT(100 - (0.025 - view[1]) * view[2], 0.0);
}

TEST_F(ViewServerTest, ClickAtADiskCentreNamesItOnThatState) {
  const Snapshot s = row(1e-3, 0.002);
  const std::string url = "/api/pick?state=1&x=" + std::to_string(s.x[3]) + "&y=" + std::to_string(s.y[3]);
  const auto res = client_->Get(url);
  ASSERT_TRUE(res);
  ASSERT_EQ(res->status, 200) << res->body;
  const auto json = nlohmann::json::parse(res->body);
  EXPECT_TRUE(json["found"].get<bool>());
  EXPECT_EQ(json["id"].get<int>(), 13);
  EXPECT_NEAR(json["force"].get<double>(), 1.3, 1e-6);
  // 2.5 mm right of that centre, on state 0 (the row 2 mm to the left): 4.5 mm from disk
  // 13 (outside its 3 mm) and 2.5 mm from disk 14 (inside): the pick reads the state asked.
  const auto moved = client_->Get("/api/pick?state=0&x=" + std::to_string(s.x[3] + 0.0025) +
                                  "&y=" + std::to_string(s.y[3]));
  ASSERT_TRUE(moved);
  EXPECT_EQ(nlohmann::json::parse(moved->body)["id"].get<int>(), 14);
}

TEST_F(ViewServerTest, BadRequestsGetA4xxWithAMessage) {
  struct Case {
    const char* path;
    int status;
  };
  const Case cases[] = {
      {"/api/frame?state=2", 404},                                // unknown state index
      {"/api/frame?state=99999999999999999999", 400},             // overflows
      {"/api/frame?state=1&width=100000&height=100000", 400},     // absurd size
      {"/api/frame?state=1&width=0&height=0", 400},
      {"/api/frame?state=1&width=abc", 400},                      // malformed numbers
      {"/api/frame?state=1&window=0,0,nan,1", 400},
      {"/api/frame?state=1&range=1e999,2", 400},
      {"/api/frame?state=1&state=0", 400},
      {"/api/pick?state=0&x=0.01", 400},
      {"/api/export.mp4?state=0&first=1&last=0", 400},
      {"/api/file?name=../secret.txt", 404},                      // out of the run folder
      {"/api/file?name=%2e%2e%2fsecret.txt", 404},
      {"/api/file?name=states/state_00000.bin", 404},
      {"/../secret.txt", 404},
      {"/..%2fsecret.txt", 404},
      {"/api/nothing", 404},                                      // unknown routes
      {"/nothing.html", 404},
      {"/api/live", 409},                                         // not a live run
  };
  for (const Case& c : cases) {
    const auto res = client_->Get(c.path);
    ASSERT_TRUE(res) << c.path;
    EXPECT_EQ(res->status, c.status) << c.path << ": " << res->body;
    EXPECT_GT(res->body.size(), 10u) << c.path;
    EXPECT_EQ(res->body.find("outside the run folder"), std::string::npos) << c.path;
  }
  const auto post = client_->Post("/api/live/step", "", "text/plain");
  ASSERT_TRUE(post);
  EXPECT_EQ(post->status, 409);
  // Still answering.
  const auto run = client_->Get("/api/run");
  ASSERT_TRUE(run);
  EXPECT_EQ(nlohmann::json::parse(run->body)["states"].get<int>(), 2);
}

TEST_F(ViewServerTest, APortInUseIsRefused) {
  ViewServer second(*api_);
  EXPECT_THROW(second.bind("127.0.0.1", port_), InputError);
  EXPECT_THROW(second.bind("203.0.113.7", 0), InputError);  // not an address of this machine
}

TEST_F(ViewServerTest, PageAndMovie) {
  const auto page = client_->Get("/");
  ASSERT_TRUE(page);
  EXPECT_EQ(page->status, 200);
  EXPECT_NE(page->body.find("viewer.js"), std::string::npos);
  const auto script = client_->Get("/viewer.js");
  ASSERT_TRUE(script);
  EXPECT_NE(script->body.find("/api/frame"), std::string::npos);
  const auto movie = client_->Get("/api/export.mp4?state=0&first=0&last=1&width=97&height=64");
  ASSERT_TRUE(movie);
  ASSERT_EQ(movie->status, 200) << movie->body;
  ASSERT_GT(movie->body.size(), 100u);
  EXPECT_EQ(movie->body.substr(4, 4), "ftyp");  // an MP4 file starts with its ftyp box
}

}  // namespace
}  // namespace crater
