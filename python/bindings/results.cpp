// What solves return: Trajectory, the certificate, hints, local optima, Result, and the statuses.
#include "bindings.hpp"
#include "calls.hpp"
#include "fields.hpp"

#include <omnitraj/omnitraj.hpp>

#include <nanobind/eigen/dense.h>
#include <nanobind/stl/string.h>
#include <nanobind/stl/tuple.h>
#include <nanobind/stl/vector.h>

#include <deque>
#include <sstream>
#include <tuple>

namespace omnitraj::python {
namespace {

// one(time) at a time t [s], or many(times) at each of a 1-D array of times; t named in its errors.
template <class One, class Many>
nb::object at_times(nb::handle t, One one, Many many) {
  if (PyFloat_Check(t.ptr()) || PyLong_Check(t.ptr())) return one(to_float(t, "t"));
  const nb::object times = real_array(t, "t", "a float or a 1-D array of floats");
  if (ndim(times) == 0) return one(to_float(t, "t"));
  if (ndim(times) != 1) throw InvalidInput("t", "expected a float or a 1-D array, got shape " + shape_of(times));
  return many(nb::cast<Eigen::VectorXd>(times));
}

// The k-th derivative [m/s^k] at a time t [s] (a 2-vector) or at each of an array of times (rows).
nb::object derivative_at(const Trajectory& trajectory, nb::handle t, int k) {
  return at_times(
      t, [&](double time) { return nb::cast(trajectory.derivative(time, k)); },
      [&](const Eigen::VectorXd& times) { return nb::cast(trajectory.derivative(times, k)); });
}

// A trajectory of one polynomial, else InvalidInput naming what was asked for: a route of pieces
// has a coefficient vector per piece.
const Trajectory& single(const Trajectory& t, const char* what) {
  if (t.piece_count() > 1)
    throw InvalidInput(what, "a trajectory of " + std::to_string(t.piece_count()) +
                                 " pieces has one per piece: read it from each of .pieces");
  return t;
}

nb::tuple piece_state(const Trajectory& t) {
  return nb::make_tuple(Eigen::VectorXd(t.x_chebyshev()), Eigen::VectorXd(t.y_chebyshev()), t.duration());
}

// theta^(k) at a time t [s] (a float) or at each of an array of times (a 1-D array).
nb::object heading_at(const Trajectory& trajectory, nb::handle t, int k) {
  if (!trajectory.heading_trajectory()) throw InvalidInput("heading", "this trajectory has none (Problem.heading plans one)");
  return at_times(
      t, [&](double time) { return nb::object(nb::float_(trajectory.heading(time, k))); },
      [&](const Eigen::VectorXd& times) {
        Eigen::VectorXd out(times.size());
        for (Eigen::Index i = 0; i < times.size(); ++i) out(i) = trajectory.heading(times(i), k);
        return nb::cast(out);
      });
}

Trajectory from_state(const nb::tuple& state) {
  return Trajectory::from_chebyshev(nb::cast<Eigen::VectorXd>(state[0]), nb::cast<Eigen::VectorXd>(state[1]),
                                    nb::cast<double>(state[2]));
}

std::string repr(const ConstraintMargin& c) {
  std::ostringstream out;
  out << "ConstraintMargin(" << c.name << ", relative_margin=" << c.relative_margin() << ", time=" << c.time << ")";
  return out.str();
}

}  // namespace

void bind_results(nb::module_& m) {
  nb::enum_<Status> status(m, "Status", "The outcome of a solve; only solved promises a certified trajectory.");
  status.value("solved", Status::solved, "Converged, and the exact certificate shows every constraint holds.")
      .value("infeasible", Status::infeasible, "Proven: a hint carries the proof; the least-violating trajectory is returned.")
      .value("no_solution_found", Status::no_solution_found,
             "Ipopt stopped at a point of local infeasibility; nothing proves the problem infeasible.")
      .value("max_iterations", Status::max_iterations, "The iteration limit was reached first.")
      .value("time_limit", Status::time_limit, "The wall-time limit (Options.max_time) was reached first.")
      .value("uncertified", Status::uncertified, "The optimizer converged, but the exact certificate found a violation.")
      .value("numerical_error", Status::numerical_error, "The optimizer stopped on a numerical failure.")
      .value("invalid_input", Status::invalid_input,
             "Misuse, in the C++ firmware profile alone (built without exceptions); Python raises InvalidInput.");
  named(status);

  nb::enum_<ConstraintKind> kind(m, "ConstraintKind", "Which family of the paper a constraint belongs to.");
  kind.value("obstacle", ConstraintKind::obstacle).value("velocity", ConstraintKind::velocity)
      .value("acceleration", ConstraintKind::acceleration).value("wall", ConstraintKind::wall)
      .value("bound", ConstraintKind::bound).value("heading_rate", ConstraintKind::heading_rate)
      .value("heading_acceleration", ConstraintKind::heading_acceleration).value("wheel_speed", ConstraintKind::wheel_speed);
  named(kind);

  nb::enum_<HintCode> code(m, "HintCode", "What a hint is about: a stable identifier; the proofs of infeasibility among them.");
  for (int c = 0; c <= static_cast<int>(HintCode::no_plain_reason); ++c) {  // no_plain_reason is the last
    static std::deque<std::string> names;                                     // nanobind keeps the pointers
    names.push_back(to_string(static_cast<HintCode>(c)));
    code.value(names.back().c_str(), static_cast<HintCode>(c));
  }
  named(code);
  code.def_prop_ro("is_proof", [](HintCode c) { return is_proof(c); }, "True for the codes that prove the problem infeasible.");

  nb::enum_<Start> start(m, "Start", "Where the local solve that produced a result started: the rungs of solve's portfolio.");
  start.value("none", Start::none, "No solve ran: proven infeasible from the data alone.")
      .value("guess", Start::guess, "The caller's initial guess.")
      .value("unconstrained", Start::unconstrained, "The optimum of the cost without constraints.")
      .value("pushed", Start::pushed, "The unconstrained optimum pushed out of the shapes it enters.")
      .value("bent", Start::bent, "The unconstrained optimum bent to one side of the motion.")
      .value("roadmap", Start::roadmap, "A way through clutter on a grid of the static shapes.")
      .value("other_side", Start::other_side, "The pushed path with one shape it entered passed on its other side.")
      .value("space_time", Start::space_time, "A way through space and time: past each moving shape before or after it.")
      .value("global_search", Start::global_search, "A node of the global search: the shapes passed on assigned sides.")
      .value("last_plan", Start::last_plan, "The Planner's last certified plan, advanced to now.")
      .value("route", Start::route, "A route of pieces along the shortest way round the static shapes.");
  named(start);

  nb::enum_<Rung> rung(m, "Rung", "Which rung of the Planner's ladder a plan is of: goal, slipped, stop, nominal_goal, nominal_stop, evasive, last_success.");
  rung.value("goal", Rung::goal, "The problem as given: the goal at tf.")
      .value("slipped", Rung::slipped, "The goal reached later: tf extended (certified).")
      .value("stop", Rung::stop, "A stop at rest anywhere clear of every shape, within a short horizon (certified).")
      .value("nominal_goal", Rung::nominal_goal, "The goal certified against the shapes without their growth.")
      .value("nominal_stop", Rung::nominal_stop, "A stop certified against the shapes without their growth.")
      .value("evasive", Rung::evasive, "Nothing certified: the move that keeps the largest exact clearance.")
      .value("last_success", Rung::last_success, "Nothing certified, and the plan followed keeps the most clearance.");
  named(rung);

  nb::class_<Trajectory> trajectory(m, "Trajectory", "x(t), y(t), polynomials of degree n on [0, tf] (eqs. 12-17), or a route of such pieces one after the other.");
  def_init<Trajectory, 3>(
      trajectory,
      {{"x_coeffs", "numpy.typing.ArrayLike", {}}, {"y_coeffs", "numpy.typing.ArrayLike", {}}, {"tf", "float", {}}}, 3,
      [](Trajectory* self, const std::vector<nb::object>& v) {
        Eigen::VectorXd x = to_vector(v[0], "x_coeffs");  // in order: the first wrong argument is named
        Eigen::VectorXd y = to_vector(v[1], "y_coeffs");
        new (self) Trajectory(std::move(x), std::move(y), to_float(v[2], "tf"));
      });
  trajectory.def_static(
      "from_pieces",
      [](nb::handle pieces) {
        if (is_str(pieces) || !PySequence_Check(pieces.ptr()))
          type_error("pieces", "expected a list of omnitraj.Trajectory, got " + type_of(pieces));
        std::vector<Trajectory> items;
        for (std::size_t k = 0; k < nb::len(pieces); ++k)
          items.push_back(to_instance<Trajectory>(pieces[k], "pieces[" + std::to_string(k) + "]"));
        return Trajectory::from_pieces(std::move(items));
      },
      nb::arg("pieces").none(), nb::sig("def from_pieces(pieces: collections.abc.Sequence[Trajectory]) -> Trajectory"),
      "The pieces one after the other, each from its own t = 0, as one trajectory (a route); all of one degree.");
  trajectory.def_prop_ro("degree", &Trajectory::degree, "The degree n (of every piece).")
      .def_prop_ro("duration", &Trajectory::duration, "tf [s] (of all the pieces).")
      .def_prop_ro("piece_count", &Trajectory::piece_count, "The number of pieces: 1 for a single polynomial.")
      .def_prop_ro("pieces", [](const Trajectory& t) { return to_python(t.pieces()); },
                   nb::sig("def pieces(self, /) -> tuple[Trajectory, ...]"),
                   "The pieces in order, each a single polynomial of its own duration (itself, if one).")
      .def_prop_ro("knots", [](const Trajectory& t) { return to_python(t.knots()); },
                   "Where the pieces meet, from 0 to the duration [s]: piece_count + 1 times.")
      .def_prop_ro("x_coeffs", [](const Trajectory& t) { return to_python(single(t, "x_coeffs").x_coeffs()); },
                   "a_0..a_n, ascending powers of t (eq. 12); of pieces: see pieces.")
      .def_prop_ro("y_coeffs", [](const Trajectory& t) { return to_python(single(t, "y_coeffs").y_coeffs()); },
                   "b_0..b_n, ascending powers of t (eq. 13); of pieces: see pieces.");
  // The float overload is the fast path for one time and gives the stubs its 2-vector; the other
  // takes anything else, one time or many, and names t in its errors.
  const char* derivatives[][3] = {{"position", "(x, y) [m]", "Rows (x, y) [m]"},
                                  {"velocity", "(vx, vy) [m/s]", "Rows (vx, vy) [m/s]"},
                                  {"acceleration", "(ax, ay) [m/s^2]", "Rows (ax, ay) [m/s^2]"}};
  for (int k = 0; k < 3; ++k) {
    static std::deque<std::string> texts;  // nanobind keeps the pointers
    texts.push_back(std::string(derivatives[k][1]) + " at t [s].");
    const char* one = texts.back().c_str();
    texts.push_back("def " + std::string(derivatives[k][0]) + "(self, t: numpy.typing.ArrayLike) -> numpy.typing.NDArray[numpy.float64]");
    const char* many_signature = texts.back().c_str();
    texts.push_back(std::string(derivatives[k][2]) + " at each t [s] of a 1-D array; (2,) at a single t.");
    trajectory.def(derivatives[k][0], [k](const Trajectory& t, double time) { return t.derivative(time, k); }, nb::arg("t"), one)
        .def(derivatives[k][0], [k](const Trajectory& t, nb::handle times) { return derivative_at(t, times, k); },
             nb::arg("t").none(), nb::sig(many_signature), texts.back().c_str());
  }
  trajectory.def(
      "derivative", [](const Trajectory& t, nb::handle times, nb::handle k) { return derivative_at(t, times, to_int(k, "k")); },
      nb::arg("t").none(), nb::arg("k").none(),
      nb::sig("def derivative(self, t: numpy.typing.ArrayLike, k: int) -> numpy.typing.NDArray[numpy.float64]"),
      "The k-th time derivative of (x, y) [m/s^k] at t [s] (a float or a 1-D array); zero for k > degree.");
  const char* headings[][2] = {{"heading", "theta [rad]"}, {"heading_rate", "omega = theta' [rad/s]"},
                               {"heading_acceleration", "alpha = theta'' [rad/s^2]"}};
  for (int k = 0; k < 3; ++k) {
    static std::deque<std::string> texts;  // nanobind keeps the pointers
    texts.push_back("def " + std::string(headings[k][0]) + "(self, t: numpy.typing.ArrayLike) -> typing.Any");
    const char* signature = texts.back().c_str();
    texts.push_back(std::string(headings[k][1]) + " at t [s] (a float, or a 1-D array: one per time); InvalidInput without a heading.");
    trajectory.def(headings[k][0], [k](const Trajectory& t, nb::handle times) { return heading_at(t, times, k); }, nb::arg("t").none(),
                   nb::sig(signature), texts.back().c_str());
  }
  trajectory.def_prop_ro("heading_trajectory", [](const Trajectory& t) { return to_python(t.heading_trajectory()); },
                         nb::sig("def heading_trajectory(self, /) -> Trajectory | None"),
                         "The planned heading as a trajectory whose x(t) is theta(t) [rad]; None without one.");
  trajectory.def(
      "with_heading", [](const Trajectory& t, nb::handle theta) { return t.with_heading(to_path(theta, "theta")); },
      nb::arg("theta").none(), nb::sig("def with_heading(self, theta: Trajectory | None) -> Trajectory"),
      "This trajectory with the heading theta(t) = theta's x(t) (one polynomial of the same duration); None: without one.");
  trajectory.def("state", [](const Trajectory& t, nb::handle time) { return t.state(to_float(time, "t")); }, nb::arg("t").none(),
                 nb::sig("def state(self, t: float) -> numpy.typing.NDArray[numpy.float64]"),
                 "(x, y, vx, vy) [m, m/s] at t [s]: the state a replan starts from.");
  trajectory.def("tail", [](const Trajectory& t, nb::handle t0) { return t.tail(to_float(t0, "t0")); }, nb::arg("t0").none(),
                 nb::sig("def tail(self, t0: float) -> Trajectory"),
                 "The part from t0 [s] to the end as a trajectory whose t = 0 is t0 (exact re-expansion); t0 in [0, tf).");
  trajectory.def("__repr__", [](const Trajectory& t) {
    return "Trajectory(degree=" + std::to_string(t.degree()) + ", tf=" + nb::cast<std::string>(nb::repr(nb::float_(t.duration()))) +
           (t.piece_count() > 1 ? ", pieces=" + std::to_string(t.piece_count()) : "") + ")";
  });
  // The state is the Chebyshev series the trajectory computes in (a round trip through the
  // monomial coefficients would round them): (x, y, tf) of one polynomial, a tuple of those of pieces.
  trajectory.def("__getstate__", [](const Trajectory& t) {
    if (t.heading_trajectory()) return nb::make_tuple(piece_state(t), piece_state(*t.heading_trajectory()), "heading");
    if (t.piece_count() == 1) return piece_state(t);
    nb::list pieces;
    for (const Trajectory& piece : t.pieces()) pieces.append(piece_state(piece));
    return nb::tuple(pieces);
  });
  trajectory.def("__setstate__", [](Trajectory& t, const nb::tuple& state) {
    if (state.size() == 3 && nb::isinstance<nb::str>(state[2])) {  // a polynomial with its heading
      const Trajectory path = from_state(nb::borrow<nb::tuple>(state[0]));
      new (&t) Trajectory(path.with_heading(std::make_shared<const Trajectory>(from_state(nb::borrow<nb::tuple>(state[1])))));
      return;
    }
    if (!nb::isinstance<nb::tuple>(state[0])) {
      new (&t) Trajectory(from_state(state));
      return;
    }
    std::vector<Trajectory> pieces;
    for (nb::handle piece : state) pieces.push_back(from_state(nb::borrow<nb::tuple>(piece)));
    new (&t) Trajectory(Trajectory::from_pieces(std::move(pieces)));
  });
  trajectory.def("__eq__", [](const Trajectory& a, nb::handle other) {
    if (!nb::isinstance<Trajectory>(other)) return false;
    const Trajectory& b = nb::cast<const Trajectory&>(other);
    if (a.piece_count() != b.piece_count()) return false;
    const std::vector<Trajectory> pa = a.pieces(), pb = b.pieces();
    for (std::size_t k = 0; k < pa.size(); ++k)
      if (pa[k].duration() != pb[k].duration() || pa[k].x_chebyshev() != pb[k].x_chebyshev() ||
          pa[k].y_chebyshev() != pb[k].y_chebyshev())
        return false;
    const auto &ha = a.heading_trajectory(), &hb = b.heading_trajectory();
    return !ha == !hb && (!ha || ha->x_chebyshev() == hb->x_chebyshev());
  }, nb::arg("other").none());
  // Immutable from Python, so it hashes (an Obstacle that follows it does too).
  trajectory.def("__hash__", [](const Trajectory& t) {
    std::size_t h = 0;
    for (const Trajectory& piece : t.pieces()) {
      h = h * 1000003u ^ std::hash<double>()(piece.duration());
      for (const auto& c : {piece.x_chebyshev(), piece.y_chebyshev()})
        for (Eigen::Index i = 0; i < c.size(); ++i) h = h * 1000003u ^ std::hash<double>()(c(i));
    }
    return h;
  });
  trajectory.def("__copy__", [](const Trajectory& t) { return Trajectory(t); });
  trajectory.def("__deepcopy__", [](const Trajectory& t, nb::handle) { return Trajectory(t); }, nb::arg("memo"));

  nb::class_<ConstraintMargin> margin(m, "ConstraintMargin", "The exact worst value of one constraint over [0, tf].");
  ReadOnlyFields(margin)
      .field("name", &ConstraintMargin::name, "'obstacle i', 'velocity' or 'acceleration'.")
      .field("kind", &ConstraintMargin::kind, "The constraint's family.")
      .field("index", &ConstraintMargin::index, "The obstacle's index; -1 for a limit.")
      .field("margin", &ConstraintMargin::margin,
             "min over t of d^2 - r^2 [m^2] (eq. 11), vmax^2 - |v|^2 [m^2/s^2] (eq. 6) or amax^2 - |a|^2 [m^2/s^4] (eq. 7).")
      .field("scale", &ConstraintMargin::scale, "r^2, vmax^2 or amax^2: the margin's unit of judgement.")
      .field("time", &ConstraintMargin::time, "Where the minimum is taken [s].")
      .pickle();
  margin.def_prop_ro("relative_margin", &ConstraintMargin::relative_margin, "margin / scale: >= 0 where the constraint holds.")
      .def("__repr__", &repr);

  m.attr("feasibility_tolerance") = feasibility_tolerance;
  nb::class_<Certificate> certificate(m, "Certificate", "Exact worst margins of every constraint and the boundary residual.");
  ReadOnlyFields(certificate)
      .field("constraints", &Certificate::constraints, "Per constraint, its exact worst margin and where.")
      .field("boundary_error", &Certificate::boundary_error,
             "Largest residual of the eight boundary conditions (eqs. 3-4), relative to the problem's size.")
      .pickle();
  certificate
      .def(
          "feasible", [](const Certificate& c, nb::handle tolerance) { return c.feasible(to_float(tolerance, "tolerance")); },
          nb::arg("tolerance").none() = feasibility_tolerance,
          nb::sig("def feasible(self, tolerance: float = feasibility_tolerance) -> bool"),
          "True when every relative margin is >= -tolerance and the boundary error is <= tolerance.")
      .def("worst", &Certificate::worst, nb::rv_policy::reference_internal,
           "The constraint with the smallest relative margin (a NaN one first), or None.")
      .def("__len__", [](const Certificate& c) { return c.constraints.size(); })
      .def(
          "__getitem__",
          [](const Certificate& c, nb::handle index) {
            const auto size = static_cast<int>(c.constraints.size());
            int i = to_int(index, "index");
            if (i < 0) i += size;  // from the end, as lists count
            if (i < 0 || i >= size) throw nb::index_error("index: out of range");
            return c.constraints[static_cast<std::size_t>(i)];
          },
          nb::arg("index").none(), nb::sig("def __getitem__(self, index: int, /) -> ConstraintMargin"))
      .def("__repr__", [](const Certificate& c) {
        std::string out = "Certificate(boundary_error=" + nb::cast<std::string>(nb::repr(nb::float_(c.boundary_error)));
        for (const auto& item : c.constraints) out += ", " + repr(item);
        return out + ")";
      });

  nb::class_<Hint> hint(m, "Hint", "A plain reason why a problem failed, found only where it can be shown.");
  ReadOnlyFields(hint)
      .field("code", &Hint::code, "What the hint is about.")
      .field("message", &Hint::message, "The reason in words, with its numbers.")
      .field("value", &Hint::value, "The number it is about (a margin, the smallest tf [s], a degree); NaN where none.")
      .pickle();
  hint.def("__repr__", [](const Hint& h) { return "Hint(" + to_string(h.code) + ": " + h.message + ")"; });

  nb::class_<LocalOptimum> optimum(m, "LocalOptimum", "One distinct certified local optimum met by the global search.");
  ReadOnlyFields(optimum)
      .field("cost", &LocalOptimum::cost, "J (eq. 2).")
      .field("trajectory", &LocalOptimum::trajectory, "The trajectory.")
      .field("sides", &LocalOptimum::sides, "Per obstacle: +1 left of the motion at the closest approach, -1 right.")
      .pickle();
  optimum.def("__repr__", [](const LocalOptimum& o) {
    std::ostringstream out;
    out << "LocalOptimum(cost=" << o.cost << ", sides=[";
    for (std::size_t i = 0; i < o.sides.size(); ++i) out << (i ? ", " : "") << o.sides[i];
    out << "])";
    return out.str();
  });

  nb::class_<Result> result(m, "Result", "What a solve returns: always a trajectory (the best point reached) and its certificate.");
  ReadOnlyFields(result)
      .field("status", &Result::status, "How the solve ended; only solved promises a feasible trajectory.")
      .field("trajectory", &Result::trajectory, "The trajectory; x_coeffs and y_coeffs are the paper's a_m, b_m.")
      .field("cost", &Result::cost, "J (eq. 2) of the trajectory, exact.")
      .field("certificate", &Result::certificate, "Exact worst margins of every constraint over [0, tf].")
      .field("engine", &Result::engine, "The engine whose local solve produced the trajectory; auto where none ran (proven first).")
      .field("start", &Result::start, "Where that local solve started (Start); none where none ran.")
      .field("rung", &Result::rung, "Which rung of the Planner's ladder the plan is of (Rung); goal for solve().")
      .field("iterations", &Result::iterations, "The engines' iterations, summed over every local solve of the call.")
      .field("solve_time", &Result::solve_time, "Wall time of the call [s], set-up and certificate included.")
      .field("message", &Result::message, "The engine's own word on how it stopped.")
      .field("hints", &Result::hints, "Why the problem failed, where that can be shown; empty on success.")
      .field("optima", &Result::optima, "Global search: every distinct local optimum found, cheapest first.")
      .pickle();
  result.def_prop_ro("success", &Result::success, "True only for Status.solved, which implies a feasible certificate.")
      .def_prop_ro("x_coeffs", [](const Result& r) { return to_python(single(r.trajectory, "x_coeffs").x_coeffs()); },
                   "a_0..a_n (eq. 12); of a route: see trajectory.pieces.")
      .def_prop_ro("y_coeffs", [](const Result& r) { return to_python(single(r.trajectory, "y_coeffs").y_coeffs()); },
                   "b_0..b_n (eq. 13); of a route: see trajectory.pieces.")
      .def("to_dict", [](nb::handle self) { return nb::module_::import_("omnitraj.result_json").attr("result_to_dict")(self); },
           nb::sig("def to_dict(self) -> dict[str, typing.Any]"), "The result as plain data (omnitraj.result_json).")
      .def(
          "to_json",
          [](nb::handle self, int indent) {
            return nb::module_::import_("omnitraj.result_json").attr("result_to_json")(self, indent);
          },
          nb::arg("indent") = 2, nb::sig("def to_json(self, indent: int = 2) -> str"), "to_dict() as JSON text.")
      .def("__repr__", [](const Result& r) {
        std::ostringstream out;
        out << "Result(status=" << to_string(r.status) << ", cost=" << r.cost << ", engine=" << to_string(r.engine) << ", start=" << to_string(r.start)
            << (r.rung != Rung::goal ? ", rung=" + to_string(r.rung) : std::string())
            << ", iterations=" << r.iterations
            << ", solve_time=" << r.solve_time << ")";
        return out.str();
      });

  nb::class_<MinimumTime> minimum(m, "MinimumTime", "The shortest duration found for a problem, with its certified trajectory.");
  ReadOnlyFields(minimum)
      .field("tf", &MinimumTime::tf, "The smallest tf [s] found (within the tolerance); NaN if none.")
      .field("result", &MinimumTime::result, "The solve at that tf (or, without success, the last one tried).")
      .field("solves", &MinimumTime::solves, "How many tf were tried.")
      .pickle();
  minimum.def("__repr__", [](const MinimumTime& t) {
    return "MinimumTime(tf=" + nb::cast<std::string>(nb::repr(nb::float_(t.tf))) + ", solves=" + std::to_string(t.solves) + ")";
  });

  nb::class_<PaperScenario> scenario(m, "PaperScenario", "One of the paper's two scenarios (Table I) with its published solution.");
  ReadOnlyFields(scenario)
      .field("number", &PaperScenario::number, "1 or 2.")
      .field("problem", &PaperScenario::problem, "Table I, with r = 0.1, vmax = 1, amax = 1.5 (not printed in the paper).")
      .field("published_x", &PaperScenario::published_x, "Published a_0..a_4 (eq. 28 or 38).")
      .field("published_y", &PaperScenario::published_y, "Published b_0..b_4 (eq. 29 or 39).")
      .pickle();
}

}  // namespace omnitraj::python
