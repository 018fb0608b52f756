#include "view/view_api.hpp"

#include <cmath>
#include <cstdio>

#include <nlohmann/json.hpp>

#include "render/colormap.hpp"
#include "scene/scene_reader.hpp"
#include "view/disk_pick.hpp"
#include "view/request_error.hpp"

namespace crater {
namespace {

using Json = nlohmann::json;

std::string number(double v) {
  char text[32];
  std::snprintf(text, sizeof text, "%.9g", v);
  return text;
}

Reply jsonReply(const Json& json) {
  Reply reply;
  reply.body = json.dump();
  return reply;
}

/// NaN and infinities are not JSON: null instead.
Json finiteOrNull(double v) { return std::isfinite(v) ? Json(v) : Json(nullptr); }

Json liveJson(const LiveStatus& s) {
  return Json{{"phase", s.phase}, {"time", s.time}, {"outputs", s.outputs},
              {"message", s.message}, {"version", s.version}};
}

}  // namespace

ViewApi::ViewApi(RunReader& run, FrameService& frames, LiveSession* live)
    : run_(run), frames_(frames), live_(live) {}

std::string ViewApi::runJson() {
  Json json;
  json["run_dir"] = run_.dir().string();
  json["states"] = run_.refresh();
  json["mode"] = live_ ? "live" : "run";
  json["colour_modes"] = {"force", "speed", "size", "photoelastic", "order"};
  json["colormaps"] = Colormap::names();
  json["max_frame_side"] = kMaxFrameSide;
  // The look the scene asks for its frames, as the page's starting choice.
  const std::filesystem::path scene_path = run_.dir() / "scene.yaml";
  std::error_code error;
  if (std::filesystem::is_regular_file(scene_path, error)) {
    try {
      const SceneDef scene = readScene(scene_path.string());
      json["scene"] = scene.name;
      json["interval"] = scene.output.interval;
      json["end_time"] = scene.time.end;
      json["colour"] = scene.output.frames.colour;
      json["colormap"] = colormapFor(scene.output.frames.colour, scene.output.frames.colormap);
      json["force_chains"] = scene.output.frames.force_chains;
    } catch (const std::exception&) {
      // A scene this crater cannot read: the page's own defaults.
    }
  }
  if (live_) json["live"] = liveJson(live_->status());
  return json.dump();
}

Reply ViewApi::get(const std::string& route, const QueryParams& params) {
  if (route == "run") {
    Reply reply;
    reply.body = runJson();
    return reply;
  }
  if (route == "frame") return frame(params, false);
  if (route == "export.png") return frame(params, true);
  if (route == "export.mp4") return movie(params);
  if (route == "pick") return pick(params);
  if (route == "trajectory") return trajectory();
  if (route == "colormap") return colormap(params);
  if (route == "file") return file(params);
  if (route == "live") {
    if (!live_) throw RequestError(409, "not a live run: start one with crater view SCENE.yaml");
    return jsonReply(liveJson(live_->status()));
  }
  throw RequestError(404, "no route /api/" + route.substr(0, 60));
}

Reply ViewApi::post(const std::string& route, const QueryParams&) {
  if (route != "live/pause" && route != "live/resume" && route != "live/step") {
    throw RequestError(404, "no route POST /api/" + route.substr(0, 60));
  }
  if (!live_) {
    throw RequestError(409, "a stored run cannot be paused or stepped; crater view SCENE.yaml "
                            "runs a scene live");
  }
  if (route == "live/pause") live_->pause();
  if (route == "live/resume") live_->resume();
  if (route == "live/step") live_->step();
  return jsonReply(liveJson(live_->status()));
}

Reply ViewApi::frame(const QueryParams& params, bool download) {
  const FrameRequest request = parseFrameRequest(params, run_.stateCount());
  const FrameResult result = frames_.frame(request);
  Reply reply;
  reply.content_type = "image/png";
  reply.body = result.png;
  reply.headers["X-Crater-Time"] = number(result.time);
  reply.headers["X-Crater-View"] = number(result.centre_x) + "," + number(result.centre_y) +
                                   "," + number(result.pixels_per_metre);
  reply.headers["X-Crater-Range"] = number(result.range.first) + "," + number(result.range.second);
  reply.headers["X-Crater-Label"] = result.colour_label;
  reply.headers["Cache-Control"] = "no-store";
  if (download) {
    char name[64];
    std::snprintf(name, sizeof name, "attachment; filename=\"crater_state_%05d.png\"",
                  request.state);
    reply.headers["Content-Disposition"] = name;
  }
  return reply;
}

Reply ViewApi::pick(const QueryParams& params) {
  const PickRequest request = parsePickRequest(params, run_.stateCount());
  const std::shared_ptr<const Snapshot> snapshot = run_.state(request.state);
  const std::optional<DiskInfo> disk = request.id ? findDisk(*snapshot, *request.id)
                                                  : pickDisk(*snapshot, request.x, request.y);
  Json json{{"found", disk.has_value()}, {"time", snapshot->time}};
  if (disk) {
    json["id"] = disk->id;
    json["kind"] = disk->kind;
    json["x"] = disk->x;
    json["y"] = disk->y;
    json["radius"] = disk->radius;
    json["vx"] = disk->vx;
    json["vy"] = disk->vy;
    json["omega"] = disk->omega;
    json["contacts"] = disk->contacts;
    json["force"] = disk->force;
    json["max_contact_force"] = disk->max_contact_force;
  }
  return jsonReply(json);
}

Reply ViewApi::trajectory() {
  const TrajectoryTable t = run_.trajectory();
  Json json{{"t", t.t},   {"x", t.x},         {"y", t.y},
            {"vx", t.vx}, {"vy", t.vy},       {"omega", t.omega},
            {"depth", t.depth}, {"surface_y", finiteOrNull(t.surface_y)}, {"radius", t.radius}};
  return jsonReply(json);
}

Reply ViewApi::colormap(const QueryParams& params) {
  const Colormap map(params.choice("name", Colormap::names(), "viridis"));
  Json colours = Json::array();
  for (int i = 0; i < Colormap::kEntries; ++i) {
    const Rgb8 c = map.entry(i);
    char text[8];
    std::snprintf(text, sizeof text, "#%02x%02x%02x", c[0], c[1], c[2]);
    colours.push_back(text);
  }
  return jsonReply(colours);
}

Reply ViewApi::file(const QueryParams& params) {
  const std::string name = checkedRunFileName(params.text("name").value_or(""));
  const std::optional<std::string> text = run_.runFile(name);
  if (!text) throw RequestError(404, name + " is not in the run folder (yet)");
  Reply reply;
  reply.content_type = name.ends_with(".json") ? "application/json" : "text/plain";
  reply.body = *text;
  return reply;
}

Reply ViewApi::movie(const QueryParams& params) {
  const MovieRequest request = parseMovieRequest(params, run_.stateCount());
  Reply reply;
  reply.content_type = "video/mp4";
  reply.body = frames_.movie(request);
  char name[80];
  std::snprintf(name, sizeof name, "attachment; filename=\"crater_states_%05d-%05d.mp4\"",
                request.first, request.last);
  reply.headers["Content-Disposition"] = name;
  return reply;
}

}  // namespace crater
