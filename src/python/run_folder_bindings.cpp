// What crater.open_run() reads through the C++ code that wrote it: the stored states
// (io/state_store.hpp) as numpy arrays, and frames drawn from them on demand by the
// off-screen renderer with the run's scene.yaml, as `crater render` draws them.
#include <pybind11/stl.h>

#include <filesystem>
#include <memory>
#include <optional>

#include "core/errors.hpp"
#include "io/state_store.hpp"
#include "python/bindings.hpp"
#include "scene/scene_reader.hpp"
#ifdef CRATER_HAVE_RENDER
#include "render/auto_camera.hpp"
#include "render/media_sink.hpp"
#include "render/renderer.hpp"
#endif

namespace crater::python {
namespace {

struct StateContactRow {
  std::int64_t i, j;
  float normal_force, tangential_force;
};

/// A stored state as a dict: time, the box, and per body (in id order) arrays.
py::dict stateDict(const std::string& path) {
  const Snapshot s = readState(path);
  const std::size_t n = s.size();
  // Rows in id order: a stored state keeps the engine's order.
  std::vector<std::size_t> row(n);
  for (std::size_t k = 0; k < n; ++k) {
    if (s.id[k] >= n) throw InputError(path + ": body id " + std::to_string(s.id[k]) + " out of range");
    row[s.id[k]] = k;
  }
  auto byId = [&](const auto& values) {
    using T = typename std::decay_t<decltype(values)>::value_type;
    py::array_t<T> out(static_cast<py::ssize_t>(n));
    T* data = out.mutable_data();
    for (std::size_t id = 0; id < n; ++id) data[id] = values[row[id]];
    return out;
  };
  py::dict d;
  d["time"] = s.time;
  d["box"] = py::make_tuple(s.box_width, s.box_height);
  d["walls"] = py::make_tuple(s.wall_left, s.wall_right, s.wall_bottom, s.wall_top);
  d["id"] = byId(s.id);
  std::vector<std::uint8_t> kind(n);
  for (std::size_t k = 0; k < n; ++k) kind[k] = static_cast<std::uint8_t>(s.kind[k]);
  d["kind"] = byId(kind);
  d["x"] = byId(s.x);
  d["y"] = byId(s.y);
  d["vx"] = byId(s.vx);
  d["vy"] = byId(s.vy);
  d["omega"] = byId(s.omega);
  d["angle"] = byId(s.angle);
  d["radius"] = byId(s.radius);
  d["contact_force"] = byId(s.contact_force);
  py::array_t<StateContactRow> contacts(static_cast<py::ssize_t>(s.contacts.size()));
  auto out = contacts.mutable_unchecked<1>();
  for (std::size_t k = 0; k < s.contacts.size(); ++k) {
    const SnapshotContact& c = s.contacts[k];
    const std::int64_t j = c.j < 0 ? c.j : static_cast<std::int64_t>(s.id[static_cast<std::size_t>(c.j)]);
    out(static_cast<py::ssize_t>(k)) = {static_cast<std::int64_t>(s.id[static_cast<std::size_t>(c.i)]), j,
                                        c.normal_force, c.tangential_force};
  }
  d["contacts"] = contacts;
  return d;
}

std::vector<std::string> statePaths(const std::string& run_dir) {
  std::vector<std::string> paths;
  for (const auto& p : listStates(run_dir)) paths.push_back(p.string());
  return paths;
}

#ifdef CRATER_HAVE_RENDER
/// Frames of one run folder: its scene.yaml's output.frames look (or the movie's, or the
/// defaults), the auto camera fixed as the run fixed it, one renderer kept between frames.
class FrameRenderer {
 public:
  FrameRenderer(const std::string& run_dir, const std::vector<std::string>& sets) : dir_(run_dir) {
    const SceneDef scene = readScene((dir_ / "scene.yaml").string(), sets);
    const OutputDef& o = scene.output;
    output_ = o.frames.present || !o.movie.present ? "frames" : "movie";
    base_ = output_ == "frames" ? frameSettings(o.frames) : movieSettings(o.movie);
    const std::vector<std::filesystem::path> states = listStates(dir_);
    if (states.empty()) throw InputError(dir_.string() + ": no stored states to draw (states/ is empty)");
    first_ = readState(states.front());
  }

  py::array render(const std::string& state_path, const std::string& colour, int width, int height) {
    RenderSettings settings = base_;
    if (!colour.empty()) settings.colour = colour;
    if (width > 0) settings.width = width;
    if (height > 0) settings.height = height;
    settings.camera = runCamera(settings.camera, dir_, output_, first_);
    if (!renderer_) {
      renderer_ = std::make_unique<Renderer>(settings);
    } else {
      renderer_->setSettings(settings);
    }
    const Snapshot s = readState(state_path);
    Image image;
    {
      py::gil_scoped_release release;
      image = renderer_->render(s);
    }
    py::array_t<std::uint8_t> out({image.height, image.width, 4});
    std::copy(image.rgba.begin(), image.rgba.end(), out.mutable_data());
    return out;
  }

 private:
  std::filesystem::path dir_;
  std::string output_;
  RenderSettings base_;
  Snapshot first_;
  std::unique_ptr<Renderer> renderer_;
};
#endif

}  // namespace

void bindRunFolder(py::module_& m) {
  PYBIND11_NUMPY_DTYPE(StateContactRow, i, j, normal_force, tangential_force);
  m.def("_read_state", &stateDict, py::arg("path"),
        "A stored state file as a dict of numpy arrays in id order (InputError if damaged)");
  m.def("_state_paths", &statePaths, py::arg("run_dir"), "The run folder's stored states, in time order");
#ifdef CRATER_HAVE_RENDER
  py::class_<FrameRenderer>(m, "_FrameRenderer")
      .def(py::init<const std::string&, const std::vector<std::string>&>(), py::arg("run_dir"),
           py::arg("sets") = std::vector<std::string>{})
      .def("render", &FrameRenderer::render, py::arg("state_path"), py::arg("colour") = std::string(),
           py::arg("width") = 0, py::arg("height") = 0);
#endif
}

}  // namespace crater::python
