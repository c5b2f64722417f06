// The classes asip.Scene, asip.Plan and asip.Run: the library's values with their arrays as
// read-only numpy views, their settings and metrics as dicts, and their files written by
// the same calls as the command line's.
#include <fmt/format.h>
#include <pybind11/stl.h>
#include <pybind11/stl/filesystem.h>

#include <filesystem>
#include <string>

#include "arrays.h"
#include "bindings.h"
#include "formats/plan_json.h"
#include "formats/scene_json.h"
#include "json_value.h"

namespace py = pybind11;

namespace asip::python {
namespace {

using Index = py::ssize_t;

/// The value of metrics[name] as an attribute; AttributeError when there is no such key.
py::object MetricAttribute(const nlohmann::ordered_json& metrics, const std::string& name,
                           const char* type) {
  if (metrics.is_object() && metrics.contains(name)) return FromJson(metrics[name]);
  throw py::attribute_error(fmt::format("'{}' object has no attribute '{}'", type, name));
}

/// A column of the elements of `items` as a 1-D view.
template <typename T, typename Item>
py::array Column(const std::vector<Item>& items, const T& first, py::handle owner) {
  const auto n = static_cast<Index>(items.size());
  if (n == 0) return Empty<T>({0});
  return View<T>(&first, {n}, {sizeof(Item)}, owner);
}

void BindScene(py::module_& m) {
  py::class_<Scene>(m, "Scene", "A scene (asip-scene/1): reference map and hidden truth.")
      .def(py::init<>())
      .def_readonly("wall_height", &Scene::wall_height, "Height of every wall [m].")
      .def_property_readonly(
          "boundary",
          [](py::object self) {
            const Scene& s = self.cast<const Scene&>();
            return Rows<double>(
                s.boundary, 2, [](const Vec2& p, Index c) -> const double& { return p[c]; }, true,
                self);
          },
          "Outer boundary, N x 2 float64 [m] (a view, no copy).")
      .def_property_readonly(
          "obstacles",
          [](py::object self) {
            const Scene& s = self.cast<const Scene&>();
            const auto n = static_cast<Index>(s.obstacles.size());
            if (n == 0) return Empty<double>({0, 2, 3});
            return View<double>(
                s.obstacles[0].min.data(), {n, 2, 3},
                {sizeof(Box), ByteOffset(&s.obstacles[0].min, &s.obstacles[0].max), sizeof(double)},
                self);
          },
          "Hidden obstacle boxes, K x 2 x 3 float64: [k, 0] the min corner, [k, 1] the max "
          "corner [m] (a view, no copy).")
      .def_property_readonly(
          "walls",
          [](const Scene& s) {
            py::list out;
            for (const Wall& w : s.walls) {
              py::array_t<double> points({static_cast<Index>(w.points.size()), Index{2}});
              auto p = points.mutable_unchecked<2>();
              for (size_t i = 0; i < w.points.size(); ++i) {
                p(i, 0) = w.points[i].x();
                p(i, 1) = w.points[i].y();
              }
              py::dict d;
              d["points"] = points;
              d["closed"] = w.closed;
              d["thickness"] = w.thickness;
              d["kind"] = w.kind;
              out.append(d);
            }
            return out;
          },
          "Interior walls as dicts {points: N x 2 float64 [m], closed, thickness [m], kind} "
          "(copies).")
      .def_property_readonly(
          "start",
          [](const Scene& s) {
            const Vec3 p = StartOf(s);
            return py::array_t<double>(3, p.data());
          },
          "Take-off position, (3,) float64 [m]: the scene's, else the default (a copy).")
      .def_property_readonly(
          "n_defects", [](const Scene& s) { return s.defects.size(); }, "Cracks on the faces.")
      .def(
          "save",
          [](const Scene& s, const std::filesystem::path& path) { SaveScene(s, path.string()); },
          py::arg("path"), "Writes the scene file (asip-scene/1), atomically.")
      .def("to_json", &SceneToJsonText, "The scene file's text.")
      .def("__repr__", [](const Scene& s) {
        return fmt::format("<asip.Scene: {} walls, {} obstacles, height {} m>", s.walls.size(),
                           s.obstacles.size(), s.wall_height);
      });
}

void BindPlan(py::module_& m) {
  py::class_<Plan>(m, "Plan",
                   "A global plan (asip-plan/1). Every key of `metrics` is also an attribute: "
                   "plan.coverage, plan.length_m, plan.n_viewpoints, ...")
      .def(py::init<>())
      .def_readonly("method", &Plan::method, "The planning method.")
      .def_property_readonly(
          "settings", [](const Plan& p) { return FromJson(p.settings); },
          "The options the plan was made with (a dict, copied).")
      .def_property_readonly(
          "metrics", [](const Plan& p) { return FromJson(p.metrics); },
          "The plan's metrics (SPEC section 4; a dict, copied).")
      .def_property_readonly(
          "viewpoints",
          [](py::object self) {
            const Plan& p = self.cast<const Plan&>();
            const auto column = [](const Viewpoint& v, Index c) -> const double& {
              return c < 3 ? v.p[c] : v.yaw;
            };
            const bool consecutive =
                p.viewpoints.empty() || Consecutive<double>(p.viewpoints[0], 4, column);
            return Rows<double>(p.viewpoints, 4, column, consecutive, self);
          },
          "Viewpoints in visiting order, N x 4 float64: x, y, z [m], yaw [rad] (a view, no copy).")
      .def_property_readonly(
          "viewpoint_pitch",
          [](py::object self) {
            const Plan& p = self.cast<const Plan&>();
            return p.viewpoints.empty() ? Empty<double>({0})
                                        : Column(p.viewpoints, p.viewpoints[0].pitch, self);
          },
          "Pitch of each viewpoint, (N,) float64 [rad], 0 = level (a view, no copy).")
      .def_property_readonly(
          "viewpoint_ids",
          [](py::object self) {
            const Plan& p = self.cast<const Plan&>();
            return p.viewpoints.empty() ? Empty<int>({0})
                                        : Column(p.viewpoints, p.viewpoints[0].id, self);
          },
          "Id of each viewpoint, (N,) int32 (a view, no copy).")
      .def_property_readonly(
          "viewpoint_clusters",
          [](py::object self) {
            const Plan& p = self.cast<const Plan&>();
            return p.viewpoints.empty() ? Empty<int>({0})
                                        : Column(p.viewpoints, p.viewpoints[0].cluster, self);
          },
          "Cluster of each viewpoint in visiting order, (N,) int32, -1 unknown (a view).")
      .def_property_readonly(
          "path",
          [](py::object self) {
            const Plan& p = self.cast<const Plan&>();
            if (p.path.empty()) return Empty<double>({0, 3});
            return Rows<double>(
                p.path, 3, [](const Vec3& q, Index c) -> const double& { return q[c]; }, true,
                self);
          },
          "The polyline flown, M x 3 float64 [m] (a view, no copy); 0 x 3 when the plan has "
          "none (its viewpoints in order).")
      .def_property_readonly(
          "clusters",
          [](const Plan& p) {
            py::list out;
            for (const ClusterInfo& c : p.clusters) out.append(py::cast(c.viewpoints));
            return out;
          },
          "Viewpoint ids of each cluster in visiting order (lists, copied).")
      .def_property_readonly(
          "sorties",
          [](const Plan& p) {
            py::list out;
            const auto point = [](const Vec3& q) { return py::make_tuple(q.x(), q.y(), q.z()); };
            for (const Sortie& s : p.sorties) {
              py::list path;
              for (const Vec3& q : s.path) path.append(point(q));
              py::dict d;
              d["id"] = s.id;
              d["home"] = point(s.home);
              d["land"] = point(s.land);
              d["viewpoints"] = py::cast(s.viewpoints);
              d["path"] = path;
              d["flight_time_s"] = s.flight_time_s;
              out.append(d);
            }
            return out;
          },
          "The sorties in flying order (asip plan --max-flight-s), each a dict: id, home and "
          "land (x, y, z) [m], viewpoints (ids), path (points [m]), flight_time_s [s]; empty: "
          "one flight (copied).")
      .def("omit_timings", py::overload_cast<Plan*>(&OmitTimings),
           "Sets the wall-clock figures to 0 (as `asip plan --no-timing`), so the same inputs "
           "write the same bytes.")
      .def(
          "save",
          [](const Plan& p, const std::filesystem::path& path) { SavePlan(p, path.string()); },
          py::arg("path"), "Writes the plan file (asip-plan/1), atomically.")
      .def("__getattr__",
           [](const Plan& p, const std::string& name) {
             return MetricAttribute(p.metrics, name, "asip.Plan");
           })
      .def("__repr__", [](const Plan& p) {
        return fmt::format("<asip.Plan {}: {} viewpoints, {} clusters>", p.method,
                           p.viewpoints.size(), p.clusters.size());
      });
}

void BindRun(py::module_& m) {
  py::class_<Run>(m, "Run",
                  "A flight (asip-run/1). Every key of `metrics` is also an attribute: "
                  "run.coverage, run.duration_s, run.collisions, ...")
      .def(py::init<>())
      .def_property_readonly(
          "settings", [](const Run& r) { return FromJson(r.settings); },
          "The plan's settings and the simulator's (`sim`) (a dict, copied).")
      .def_property_readonly(
          "metrics", [](const Run& r) { return FromJson(r.metrics); },
          "The run's metrics (SPEC section 4; a dict, copied).")
      .def_property_readonly(
          "plan",
          [](py::object self) -> py::object {
            const Run& r = self.cast<const Run&>();
            if (!r.plan) return py::none();
            return py::cast(&*r.plan, py::return_value_policy::reference_internal, self);
          },
          "The plan flown, or None (shares the run's memory).")
      .def_property_readonly(
          "trajectory",
          [](py::object self) {
            const Run& r = self.cast<const Run&>();
            const auto column = [](const TrajectorySample& s, Index c) -> const double& {
              return c == 0 ? s.t : c < 4 ? s.p[c - 1] : c < 7 ? s.v[c - 4] : s.yaw;
            };
            const bool consecutive =
                r.trajectory.empty() || Consecutive<double>(r.trajectory[0], 8, column);
            return Rows<double>(r.trajectory, 8, column, consecutive, self);
          },
          "Trajectory samples, T x 8 float64: t [s], x, y, z [m], vx, vy, vz [m/s], yaw [rad] "
          "(a view, no copy).")
      .def_property_readonly(
          "visits",
          [](py::object self) {
            const Run& r = self.cast<const Run&>();
            const auto column = [](const Visit& v, Index c) -> const double& {
              return c == 0 ? v.t : v.yaw;
            };
            const bool consecutive =
                r.visits.empty() || Consecutive<double>(r.visits[0], 2, column);
            return Rows<double>(r.visits, 2, column, consecutive, self);
          },
          "Viewpoint visits, V x 2 float64: t [s], yaw held [rad] (a view, no copy).")
      .def_property_readonly(
          "visit_viewpoints",
          [](py::object self) {
            const Run& r = self.cast<const Run&>();
            return r.visits.empty() ? Empty<int>({0})
                                    : Column(r.visits, r.visits[0].viewpoint, self);
          },
          "Plan viewpoint id of each visit, (V,) int32 (a view, no copy).")
      .def("omit_timings", py::overload_cast<Run*>(&OmitTimings),
           "Sets the wall-clock figures to 0 (as `asip simulate --no-timing`).")
      .def(
          "save",
          [](const Run& r, const std::filesystem::path& path) { SaveRun(r, path.string()); },
          py::arg("path"), "Writes the run file (asip-run/1), atomically.")
      .def("__getattr__",
           [](const Run& r, const std::string& name) {
             return MetricAttribute(r.metrics, name, "asip.Run");
           })
      .def("__repr__", [](const Run& r) {
        return fmt::format("<asip.Run: {} samples, {} visits>", r.trajectory.size(),
                           r.visits.size());
      });
}

}  // namespace

void BindWorld(py::module_& m) {
  BindScene(m);
  BindPlan(m);
  BindRun(m);
}

}  // namespace asip::python
