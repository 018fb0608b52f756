// crater.World: the world a scene describes, started, stepped from Python. The body arrays
// are numpy views of the World's own arrays (no copies), read-only, in the engine's order
// (it sorts bodies in space; `ids` gives each row's body id). Every call that steps ends
// with the closing half-kick done (World::step), so the views hold full-step velocities.
// Building it prepares the bed where the cache has none: with the CLI's progress line, and
// Python's signal handlers run while it works, so Ctrl-C stops it with KeyboardInterrupt.
#include <pybind11/stl.h>

#include <Python.h>

#include <chrono>
#include <functional>
#include <memory>
#include <optional>

#include "core/errors.hpp"
#include "python/bindings.hpp"
#include "run/scene_world.hpp"

namespace crater::python {
namespace {

/// One row of World.contacts(): the two bodies by id (j < 0 a wall: -1 left, -2 right,
/// -3 bottom, -4 top) and the contact's forces [N].
struct ContactRow {
  std::int64_t i, j;
  double normal_force, tangential_force;
};

struct PyWorld {
  SceneWorld built;
  /// A weak reference to the object the views hang on (ViewOwner), while any view lives.
  py::object view_owner;
  World& world() { return *built.world; }
  const Particles& particles() { return built.world->particles(); }  // settled
  bool viewsAlive() const { return view_owner && !view_owner().is_none(); }
};

/// What every view of a world keeps alive: the world itself. One per world while views of it
/// live, so add_body() can tell that some do (its arrays may move when they grow).
struct ViewOwner {
  py::object world;
};

py::object viewOwner(py::object self) {
  PyWorld& w = self.cast<PyWorld&>();
  if (w.viewsAlive()) return w.view_owner();
  py::object owner = py::cast(ViewOwner{self});
  w.view_owner = py::module_::import("weakref").attr("ref")(owner);
  return owner;
}

/// Whether building stays silent: `quiet` as given, or for None silent unless sys.stderr is
/// a terminal (a notebook's is not), as crater.run decides.
bool quietFor(const py::object& quiet) {
  if (!quiet.is_none()) return quiet.cast<bool>();
  const py::object err = py::module_::import("sys").attr("stderr");
  return err.is_none() || !py::hasattr(err, "isatty") || !err.attr("isatty")().cast<bool>();
}

// Seconds between looks at Python's signals while the bed is prepared without the GIL.
constexpr double kSignalCheckSeconds = 0.05;

/// The scene's world, built (the bed prepared where the cache has none) and started, with
/// the GIL released. At its looks (every 100 settling steps), at most every
/// kSignalCheckSeconds, the preparation runs Python's signal handlers (on the main thread,
/// with the GIL); when one raises, it stops (Interrupted: the cache keeps the settling so
/// far, bed-HASH.settling, which the next preparation continues). KeyboardInterrupt (Ctrl-C)
/// comes out as the CLI's message, another exception as raised.
SceneWorld buildWorld(const SceneDef& scene, const std::string& bed_cache, bool quiet, int threads) {
  std::optional<py::error_already_set> raised;
  auto last = std::chrono::steady_clock::now();
  const std::function<bool()> interrupted = [&] {
    const auto now = std::chrono::steady_clock::now();
    if (std::chrono::duration<double>(now - last).count() < kSignalCheckSeconds) return false;
    last = now;
    py::gil_scoped_acquire acquire;
    if (PyErr_CheckSignals() == 0) return false;
    raised.emplace();  // takes the handler's exception
    return true;
  };
  try {
    py::gil_scoped_release release;
    SceneWorld built = buildSceneWorld(scene, bed_cache, quiet, interrupted, threads);
    built.world->start();
    return built;
  } catch (const Interrupted&) {
    if (raised && !raised->matches(PyExc_KeyboardInterrupt)) throw py::error_already_set(*raised);
    throw;
  }
}

// Steps between looks at Ctrl-C while stepping without the GIL.
constexpr std::int64_t kSignalCheckSteps = 4096;

void stepWorld(PyWorld& w, std::int64_t n) {
  if (n < 0) throw py::value_error("step(n): n must be 0 or more, got " + std::to_string(n));
  World& world = w.world();
  bool interrupted = false;
  {
    py::gil_scoped_release release;
    for (std::int64_t k = 0; k < n; ++k) {
      if (k + 1 == n) {
        world.step();  // the last one does the closing half-kick
      } else {
        world.advance();
      }
      if ((k + 1) % kSignalCheckSteps == 0 && k + 1 < n) {
        py::gil_scoped_acquire acquire;
        if (PyErr_CheckSignals() != 0) {
          interrupted = true;
          break;
        }
      }
    }
    if (interrupted) (void)world.particles();  // the pending half-kick, for the views
  }
  if (interrupted) throw py::error_already_set();
}

py::array_t<ContactRow> contacts(PyWorld& w) {
  const Snapshot s = w.world().snapshot(true);
  py::array_t<ContactRow> rows(static_cast<py::ssize_t>(s.contacts.size()));
  auto out = rows.mutable_unchecked<1>();
  for (std::size_t k = 0; k < s.contacts.size(); ++k) {
    const SnapshotContact& c = s.contacts[k];
    const std::int64_t j = c.j < 0 ? c.j : static_cast<std::int64_t>(s.id[static_cast<std::size_t>(c.j)]);
    out(static_cast<py::ssize_t>(k)) = {static_cast<std::int64_t>(s.id[static_cast<std::size_t>(c.i)]), j,
                                        c.normal_force, c.tangential_force};
  }
  return rows;
}

py::dict energyDict(PyWorld& w) {
  const EnergyReport e = w.world().energy();
  py::dict d;
  d["kinetic"] = e.kinetic;
  d["rotational"] = e.rotational;
  d["elastic"] = e.elastic;
  d["gravitational"] = e.gravitational;
  d["dissipated_normal"] = e.dissipated_normal;
  d["dissipated_friction"] = e.dissipated_friction;
  d["external_work"] = e.external_work;
  d["residual"] = e.residual;
  return d;
}

/// A read-only view of one double array of the particles.
template <auto kMember>
py::array doubleView(py::object self) {
  PyWorld& w = self.cast<PyWorld&>();
  const auto& v = w.particles().*kMember;
  return view(v.data(), v.size(), sizeof(double), viewOwner(self));
}

/// A read-only view of one field of every body's contact sums (32 bytes apart).
template <double ContactSums::*kField>
py::array sumsView(py::object self) {
  PyWorld& w = self.cast<PyWorld&>();
  const auto& sums = w.particles().sums;
  const double* first = sums.empty() ? nullptr : &(sums.front().*kField);
  return view(first, sums.size(), sizeof(ContactSums), viewOwner(self));
}

std::uint32_t addBody(PyWorld& w, double x, double y, double radius, double density, double vx,
                      double vy, double omega, const std::string& kind, bool fixed) {
  if (w.viewsAlive()) {
    throw std::runtime_error("add_body: views of this world's arrays are alive, and its arrays may "
                             "move as they grow; delete them first (del x) and take them again after");
  }
  if (!(radius > 0.0) || !(density > 0.0)) throw py::value_error("add_body: radius and density must be > 0");
  BodySpec spec{.x = x, .y = y, .vx = vx, .vy = vy, .omega = omega, .radius = radius, .density = density};
  if (kind == "projectile") {
    spec.kind = BodyKind::kProjectile;
  } else if (kind == "grain") {
    spec.kind = BodyKind::kGrain;
  } else if (kind != "body") {
    throw py::value_error("add_body: kind is grain, projectile or body, got '" + kind + "'");
  }
  spec.fixed = fixed;
  return w.world().addBody(spec);
}

}  // namespace

void bindWorld(py::module_& m) {
  PYBIND11_NUMPY_DTYPE(ContactRow, i, j, normal_force, tangential_force);
  py::class_<ViewOwner>(m, "_ViewOwner");
  py::class_<PyWorld>(m, "World", "The world a scene describes, started, to step from Python")
      .def(py::init([](const PyScene& scene, int threads, const std::string& bed_cache,
                       const py::object& quiet) {
             if (threads < 1 || threads > 1024) throw py::value_error("threads: give 1 to 1024");
             auto w = std::make_unique<PyWorld>();
             w->built = buildWorld(scene.def, bed_cache, quietFor(quiet), threads);
             return w;
           }),
           py::arg("scene"), py::arg("threads") = 1, py::arg("bed_cache") = std::string(),
           py::arg("quiet") = py::none(),
           "Builds the scene's world (bed from the cache, or prepared) and starts it. quiet: "
           "None shows the preparation's progress on stderr when it is a terminal. Ctrl-C "
           "while the bed is prepared raises KeyboardInterrupt, nothing cached")
      .def("step", &stepWorld, py::arg("n") = 1, "Advances n steps of dt")
      .def_property_readonly("time", [](PyWorld& w) { return w.world().time(); }, "Simulated time [s]")
      .def_property_readonly("steps", [](PyWorld& w) { return w.world().steps(); })
      .def_property_readonly("dt", [](PyWorld& w) { return w.world().dt(); }, "The step [s]")
      .def("__len__", [](PyWorld& w) { return w.particles().size(); })
      .def_property_readonly("x", &doubleView<&Particles::x>, "Centres' x [m] (view)")
      .def_property_readonly("y", &doubleView<&Particles::y>, "Centres' y [m] (view)")
      .def_property_readonly("vx", &doubleView<&Particles::vx>, "Velocities' x [m/s] (view)")
      .def_property_readonly("vy", &doubleView<&Particles::vy>, "Velocities' y [m/s] (view)")
      .def_property_readonly("omega", &doubleView<&Particles::omega>, "Angular velocities [rad/s] (view)")
      .def_property_readonly("angle", &doubleView<&Particles::angle>, "Rotation since the start [rad] (view)")
      .def_property_readonly("radius", &doubleView<&Particles::radius>, "Radii [m] (view)")
      .def_property_readonly("mass", &doubleView<&Particles::mass>, "Masses [kg] (view)")
      .def_property_readonly("fx", &sumsView<&ContactSums::fx>, "Contact force's x [N] (view)")
      .def_property_readonly("fy", &sumsView<&ContactSums::fy>, "Contact force's y [N] (view)")
      .def_property_readonly("torque", &sumsView<&ContactSums::torque>, "Contact torque [N m] (view)")
      .def_property_readonly("contact_force", &sumsView<&ContactSums::contact_force>,
                             "Sum of |F_n| over each body's contacts [N] (view)")
      .def_property_readonly(
          "ids",
          [](py::object self) {
            const std::vector<std::uint32_t>& id = self.cast<PyWorld&>().particles().id;
            return view(id.data(), id.size(), sizeof(std::uint32_t), viewOwner(self));
          },
          "Each row's body id (view)")
      .def_property_readonly(
          "kinds",
          [](py::object self) {
            const auto& kind = self.cast<PyWorld&>().particles().kind;
            return view(reinterpret_cast<const std::uint8_t*>(kind.data()), kind.size(), 1, viewOwner(self));
          },
          "Each row's kind: 0 grain, 1 projectile, 2 body (view)")
      .def("index_of", [](PyWorld& w, std::uint32_t id) {
             if (id >= w.particles().size()) throw py::index_error("no body with id " + std::to_string(id));
             return w.world().indexOf(id);
           }, py::arg("id"), "The row of the body with this id")
      .def_property_readonly("projectile_ids", [](PyWorld& w) { return w.built.projectile_ids; })
      .def("set_velocity",
           [](PyWorld& w, std::uint32_t id, std::array<double, 2> v) {
             if (id >= w.particles().size()) throw py::index_error("no body with id " + std::to_string(id));
             w.world().setVelocity(id, v[0], v[1]);
           },
           py::arg("id"), py::arg("velocity"), "Sets a body's velocity [m/s] between steps")
      .def("add_body", &addBody, py::arg("x"), py::arg("y"), py::arg("radius"),
           py::arg("density") = 2500.0, py::arg("vx") = 0.0, py::arg("vy") = 0.0,
           py::arg("omega") = 0.0, py::arg("kind") = "body", py::arg("fixed") = false,
           "Adds a body between steps [m, kg/m^3, m/s, rad/s]; returns its id")
      .def("contacts", &contacts, "The touching pairs now: ids i, j (j < 0 a wall) and forces [N]")
      .def("energy", &energyDict, "The energy terms [J]")
      .def("state_hash", [](PyWorld& w) { return w.world().stateHash(); },
           "FNV-1a over every body's state and the step count (summary.json's state_hash)")
      .def("__repr__", [](PyWorld& w) {
        return "<crater.World " + std::to_string(w.particles().size()) + " bodies, t = " +
               std::to_string(w.world().time()) + " s>";
      });
}

}  // namespace crater::python
