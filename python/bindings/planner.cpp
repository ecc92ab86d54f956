// Planner: replanning at control rate (omnitraj/plan/planner.hpp).
#include "bindings.hpp"
#include "calls.hpp"

#include <omnitraj/omnitraj.hpp>

#include <nanobind/stl/optional.h>

#include <mutex>

namespace omnitraj::python {
namespace {

// A Planner with a lock: plan() runs without the GIL, so a second Python thread calling the same
// Planner is told so instead of racing on its workspaces.
struct LockedPlanner {
  Planner planner;
  std::mutex busy;
  explicit LockedPlanner(Options options) : planner(std::move(options)) {}
};

std::unique_lock<std::mutex> claim(LockedPlanner& p) {
  std::unique_lock<std::mutex> lock(p.busy, std::try_to_lock);
  if (!lock) throw std::runtime_error("Planner: in use by another thread (one Planner per thread)");
  return lock;
}

}  // namespace

void bind_planner(nb::module_& m) {
  nb::class_<LockedPlanner> planner(
      m, "Planner",
      "Replanning at control rate: plan() again and again from the robot's state, each replan warm-started "
      "from the plan followed advanced by the time since; where no plan to the goal certifies, a ladder of "
      "certified fallbacks (a slipped arrival, a stop) or the move that keeps the most clearance (Result.rung).");
  def_init<LockedPlanner, 1>(planner, {{"options", "Options | None", nb::none()}}, 1,
                             [](LockedPlanner* self, const std::vector<nb::object>& v) {
                               new (self) LockedPlanner(v[0].is_none() ? Planner::default_options()
                                                                       : to_instance<Options>(v[0], "options"));
                             });
  def_method<LockedPlanner, 2>(
      planner, "plan", {{"problem", "Problem", {}}, {"elapsed", "float | None", nb::none()}}, 2, "Result",
      "Plans for the problem, its start the robot's state now; elapsed [s]: the time since the previous "
      "plan() (None: 0). The first call, and any after reset(), solves cold.",
      [](LockedPlanner& self, const std::vector<nb::object>& v) {
        const Problem& problem = to_instance<Problem>(v[0], "problem");
        const double elapsed = v[1].is_none() ? 0.0 : to_float(v[1], "elapsed");
        const auto lock = claim(self);
        nb::gil_scoped_release release;
        return self.planner.plan(problem, elapsed);
      });
  planner
      .def_prop_ro("following", [](LockedPlanner& p) { return p.planner.following(); },
                   "The plan the robot follows (a Result): the last certified one (rung goal, slipped or stop), or an "
                   "evasive move adopted after it; None before the first plan.")
      .def_prop_ro("last_success", [](LockedPlanner& p) { return p.planner.last_success(); },
                   "The last certified plan (a Result); None before one.")
      .def_prop_ro("age", [](LockedPlanner& p) { return p.planner.age(); }, "The time since following's t = 0 [s].")
      .def_prop_rw(
          "options", [](LockedPlanner& p) { return p.planner.options(); },
          [](LockedPlanner& p, nb::handle options) {
            const auto lock = claim(p);
            p.planner.set_options(to_instance<Options>(options, "options"));
          },
          nb::arg("options").none(), nb::for_setter(nb::sig("def options(self, options: Options, /) -> None")),
          "The options of the plans from now on (a copy; set a new Options to change them).")
      .def("reset", [](LockedPlanner& p) {
        const auto lock = claim(p);
        p.planner.reset();
      }, "Forgets the plans: the next plan() solves cold.")
      .def_static("default_options", &Planner::default_options,
                  "The options a Planner uses unless given its own: no diagnosis, max_time = 0.05 s.")
      .def_static("stop_problem", &Planner::stop_problem, nb::arg("problem"),
                  "The stop a plan's ladder tries: the same start and world, the end position free, at rest, over "
                  "the stop's horizon.");
}

}  // namespace omnitraj::python
