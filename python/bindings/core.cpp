// The Python module omnitraj._core: the C++ library's data classes and functions, numpy in and out.
#include "convert.hpp"

#include <omnitraj/omnitraj.hpp>

#include <nanobind/eigen/dense.h>
#include <nanobind/nanobind.h>
#include <nanobind/stl/string.h>
#include <nanobind/stl/vector.h>

#include <cmath>
#include <sstream>

namespace nb = nanobind;
using namespace nb::literals;
using namespace omnitraj;
using namespace omnitraj::python;

namespace {

// Array arguments take whatever numpy.asarray(value, dtype=float) takes (convert.hpp).
constexpr const char* array_like = "numpy.typing.ArrayLike";
constexpr const char* search_like = "typing.Literal['local', 'global'] | Search";

// A read-write property whose setter converts as the constructor does, so `p.start = (1, 2)` is
// `Problem(start=(1, 2), ...)`. The getter returns the member itself: arrays are views to edit in place.
template <class C, class T>
void field(nb::class_<C>& cls, const char* name, T C::*member, T (*convert)(nb::handle, const std::string&),
           const std::string& type, const char* doc) {
  const std::string setter = "def " + std::string(name) + "(self, value: " + type + ", /) -> None";
  cls.def_prop_rw(
      name, [member](const C& c) -> const T& { return c.*member; },
      [member, convert, name](C& c, nb::handle value) { c.*member = convert(value, name); },
      nb::for_setter(nb::sig(setter.c_str())), nb::for_setter("value"_a.none()), doc);
}

// A default as Python writes it, for the signatures of functions that parse their own arguments.
std::string py(double value) { return std::isinf(value) ? "float('inf')" : nb::repr(nb::float_(value)).c_str(); }
std::string py(bool value) { return value ? "True" : "False"; }
// Qualified by the module's name as imported, which stubgen recognizes as its own and strips.
template <class E>
std::string py_enum(const nb::module_& m, E value) {
  return nb::cast<std::string>(m.attr("__name__")) + "." + nb::str(nb::cast(value)).c_str();
}

// The k-th derivative [m/s^k] at a time t [s] (a 2-vector) or at each of an array of times (rows).
nb::object derivative_at(const Trajectory& trajectory, nb::handle t, int k) {
  if (PyFloat_Check(t.ptr()) || PyLong_Check(t.ptr())) return nb::cast(trajectory.derivative(to_float(t, "t"), k));
  const nb::object times = real_array(t, "t", "a float or a 1-D array of floats");
  if (ndim(times) == 0) return nb::cast(trajectory.derivative(to_float(t, "t"), k));
  if (ndim(times) != 1) throw InvalidInput("t", "expected a float or a 1-D array, got shape " + shape_of(times));
  return nb::cast(trajectory.derivative(nb::cast<Eigen::VectorXd>(times), k));
}

// solve(degree=...): 'auto', or a fixed degree for this solve.
void set_degree(nb::handle value, Problem& problem, Options& options) {
  if (PyUnicode_Check(value.ptr())) {
    const std::string degree = nb::cast<std::string>(value);
    if (degree != "auto") throw InvalidInput("degree", "must be 'auto' or an int, got '" + degree + "'");
    options.auto_degree = true;
  } else if (is_bool(value) || !PyIndex_Check(value.ptr())) {
    type_error("degree", "expected 'auto' or an int, got " + type_of(value));
  } else {
    problem.degree = to_int(value, "degree");
  }
}

// search=: 'local', 'global' (a Python keyword, hence Search.global_) or a Search.
Search to_search(nb::handle value, const std::string& field) {
  if (!PyUnicode_Check(value.ptr())) {
    Search search{};
    if (!nb::try_cast<Search>(value, search, false))
      type_error(field, "expected 'local', 'global' or an omnitraj.Search, got " + type_of(value));
    return search;
  }
  const std::string search = nb::cast<std::string>(value);
  if (search != "local" && search != "global")
    throw InvalidInput(field, "must be 'local' or 'global', got '" + search + "'");
  return search == "global" ? Search::global : Search::local;
}

// (x_coeffs, y_coeffs): named as the Options fields they become, as the library's checks name them.
void set_guess(nb::handle value, Options& options) {
  if (is_str(value) || !PySequence_Check(value.ptr()))
    type_error("initial_guess", "expected (x_coeffs, y_coeffs), got " + type_of(value));
  if (nb::len(value) != 2)
    throw InvalidInput("initial_guess", "expected (x_coeffs, y_coeffs), got " + how_many(nb::len(value)));
  options.initial_x = to_vector(value[0], "initial_x");
  options.initial_y = to_vector(value[1], "initial_y");
}

// solve_many(problems): copies, so the solves run without the GIL while Python may change the originals.
std::vector<Problem> to_problems(nb::handle value) {
  if (is_str(value) || !PySequence_Check(value.ptr()))
    type_error("problems", "expected a list of omnitraj.Problem, got " + type_of(value));
  std::vector<Problem> problems;
  for (std::size_t i = 0; i < nb::len(value); ++i)
    problems.push_back(to_instance<Problem>(value[i], "problems[" + std::to_string(i) + "]"));
  return problems;
}

// options=None, or left out: the defaults.
Options options_or_default(nb::handle value) {
  return value.is_valid() && !value.is_none() ? to_instance<Options>(value, "options") : Options{};
}

std::string repr(const ConstraintMargin& c) {
  std::ostringstream out;
  out << "ConstraintMargin(" << c.name << ", relative_margin=" << c.relative_margin() << ", time=" << c.time << ")";
  return out.str();
}

}  // namespace

NB_MODULE(_core, m) {
  m.doc() = "Optimal, collision-free polynomial trajectories for omni-directional robots";
  m.attr("__version__") = OMNITRAJ_VERSION;

  nb::enum_<Status>(m, "Status", "The outcome of a solve; only solved promises a certified trajectory.")
      .value("solved", Status::solved)
      .value("infeasible", Status::infeasible)
      .value("max_iterations", Status::max_iterations)
      .value("time_limit", Status::time_limit)
      .value("uncertified", Status::uncertified)
      .value("numerical_error", Status::numerical_error)
      .def("__str__", [](Status s) { return to_string(s); });

  nb::enum_<ConstraintKind>(m, "ConstraintKind", "Which family of the paper a constraint belongs to.")
      .value("obstacle", ConstraintKind::obstacle)
      .value("velocity", ConstraintKind::velocity)
      .value("acceleration", ConstraintKind::acceleration);

  nb::class_<Obstacle> obstacle(m, "Obstacle", "A circular obstacle: centre (x, y) [m] and radius [m] (eq. 11).");
  obstacle.def(nb::init<>())
      .def(
          "__init__",
          [](Obstacle* o, nb::handle x, nb::handle y, nb::handle radius) {
            new (o) Obstacle{to_float(x, "x"), to_float(y, "y"), to_float(radius, "radius")};
          },
          "x"_a.none(), "y"_a.none(), "radius"_a.none(),
          nb::sig("def __init__(self, x: float, y: float, radius: float) -> None"));
  field(obstacle, "x", &Obstacle::x, &to_float, "float", "Centre x [m].");
  field(obstacle, "y", &Obstacle::y, &to_float, "float", "Centre y [m].");
  field(obstacle, "radius", &Obstacle::radius, &to_float, "float", "Radius [m].");
  obstacle.def("__repr__", [](const Obstacle& o) {
        std::ostringstream out;
        out << "Obstacle(x=" << o.x << ", y=" << o.y << ", radius=" << o.radius << ")";
        return out.str();
      });

  const std::string obstacles_like =
      "collections.abc.Sequence[Obstacle | " + std::string(array_like) + "] | " + array_like;
  nb::class_<Problem> problem(m, "Problem",
                              "The paper's optimal control problem (eqs. 2-7) over polynomials of a degree.");
  problem.def(
      "__init__",
      [](Problem* self, const nb::args& args, const nb::kwargs& kwargs) {
        const Arguments in("Problem", {"start", "goal", "tf", "obstacles", "vmax", "amax", "Q", "R", "degree"}, 0, args,
                           kwargs);
        Problem p;
        if (nb::handle v = in.get("start")) p.start = to_state(v, "start");
        p.goal = to_state(in.required("goal"), "goal");
        p.tf = to_float(in.required("tf"), "tf");
        if (nb::handle v = in.get("obstacles")) p.obstacles = to_obstacles(v, "obstacles");
        if (nb::handle v = in.get("vmax")) p.vmax = to_limit(v, "vmax");
        if (nb::handle v = in.get("amax")) p.amax = to_limit(v, "amax");
        if (nb::handle v = in.get("Q"); v.is_valid() && !v.is_none()) p.Q = to_square<4>(v, "Q");
        if (nb::handle v = in.get("R"); v.is_valid() && !v.is_none()) p.R = to_square<2>(v, "R");
        if (nb::handle v = in.get("degree")) p.degree = to_int(v, "degree");
        validate(p);
        new (self) Problem(std::move(p));
      },
      nb::sig(("def __init__(self, *, start: " + std::string(array_like) + " = (0.0, 0.0, 0.0, 0.0), goal: " +
               array_like + ", tf: float, obstacles: " + obstacles_like + " = [], vmax: float | None = None, " +
               "amax: float | None = None, Q: " + array_like + " | None = None, R: " + array_like +
               " | None = None, degree: int = " + std::to_string(Problem{}.degree) + ") -> None")
                  .c_str()),
      "start, goal: (x, y, vx, vy) [m, m/s] or (x, y) at rest; tf [s]; obstacles: Obstacle or (x, y, radius) [m] "
      "each, or an (m, 3) array; vmax [m/s], amax [m/s^2]: None for no limit; Q (4x4), R (2x2): weights of eq. 2; "
      "degree n >= 4. Arrays: anything numpy.asarray takes. Raises TypeError or ValueError naming the field for "
      "invalid input.");
  field(problem, "start", &Problem::start, &to_state, array_like,
        "State (x, y, vx, vy) at t = 0 (eq. 3); (x, y) sets it at rest.");
  field(problem, "goal", &Problem::goal, &to_state, array_like,
        "State (x, y, vx, vy) at t = tf (eq. 4); (x, y) sets it at rest.");
  field(problem, "tf", &Problem::tf, &to_float, "float", "Duration [s].");
  field(problem, "obstacles", &Problem::obstacles, &to_obstacles, obstacles_like, "Circular obstacles (eq. 11).");
  field(problem, "vmax", &Problem::vmax, &to_limit, "float | None",
        "Speed limit [m/s] (eq. 6); inf (set None) for none.");
  field(problem, "amax", &Problem::amax, &to_limit, "float | None",
        "Acceleration limit [m/s^2] (eq. 7); inf (set None) for none.");
  field(problem, "Q", &Problem::Q, &to_square<4>, array_like, "State weight, symmetric PSD (eq. 2).");
  field(problem, "R", &Problem::R, &to_square<2>, array_like, "Control weight, symmetric PD (eq. 2).");
  field(problem, "degree", &Problem::degree, &to_int, "int", "Polynomial degree n (eqs. 12-13).");
  problem
      .def("validate", [](const Problem& p) { validate(p); }, "Raises ValueError naming the first invalid field.")
      .def("__repr__", [](const Problem& p) {
        std::ostringstream out;
        out << "Problem(start=(" << p.start.transpose() << "), goal=(" << p.goal.transpose() << "), tf=" << p.tf
            << ", obstacles=" << p.obstacles.size() << ", vmax=" << p.vmax << ", amax=" << p.amax
            << ", degree=" << p.degree << ")";
        return out.str();
      });

  nb::enum_<LinearSolver>(m, "LinearSolver", "The linear solver Ipopt factorizes its KKT systems with.")
      .value("automatic", LinearSolver::automatic, "Dense up to 64 variables and constraints, MUMPS beyond.")
      .value("dense", LinearSolver::dense, "Dense Bunch-Kaufman behind Ipopt's MA27 interface; reentrant.")
      .value("mumps", LinearSolver::mumps, "Debian Ipopt's MUMPS; solves with it are serialized.");

  nb::enum_<Search>(m, "Search", "Which optimum to look for.")
      .value("local", Search::local, "One local optimum.")
      .value("global_", Search::global, "Branch and bound over the sides the obstacles are passed on "
                                         "('global' is a Python keyword).");

  const Options defaults;
  nb::class_<Options> options(m, "Options", "How to solve; every field has a default.");
  options.def(
      "__init__",
      [](Options* self, const nb::args& args, const nb::kwargs& kwargs) {
        const Arguments in("Options",
                           {"tolerance", "max_iterations", "max_time", "verbosity", "minima_per_constraint",
                            "linear_solver", "search", "threads", "auto_degree", "degree_tolerance", "max_degree",
                            "diagnose"},
                           0, args, kwargs);
        Options o;
        if (nb::handle v = in.get("tolerance")) o.tolerance = to_float(v, "tolerance");
        if (nb::handle v = in.get("max_iterations")) o.max_iterations = to_int(v, "max_iterations");
        if (nb::handle v = in.get("max_time")) o.max_time = to_float(v, "max_time");
        if (nb::handle v = in.get("verbosity")) o.verbosity = to_int(v, "verbosity");
        if (nb::handle v = in.get("minima_per_constraint"))
          o.minima_per_constraint = to_int(v, "minima_per_constraint");
        if (nb::handle v = in.get("linear_solver")) o.linear_solver = to_enum<LinearSolver>(v, "linear_solver");
        if (nb::handle v = in.get("search")) o.search = to_search(v, "search");
        if (nb::handle v = in.get("threads")) o.threads = to_int(v, "threads");
        if (nb::handle v = in.get("auto_degree")) o.auto_degree = to_bool(v, "auto_degree");
        if (nb::handle v = in.get("degree_tolerance")) o.degree_tolerance = to_float(v, "degree_tolerance");
        if (nb::handle v = in.get("max_degree")) o.max_degree = to_int(v, "max_degree");
        if (nb::handle v = in.get("diagnose")) o.diagnose = to_bool(v, "diagnose");
        new (self) Options(std::move(o));
      },
      nb::sig(("def __init__(self, *, tolerance: float = " + py(defaults.tolerance) +
               ", max_iterations: int = " + std::to_string(defaults.max_iterations) +
               ", max_time: float = " + py(defaults.max_time) + ", verbosity: int = " +
               std::to_string(defaults.verbosity) + ", minima_per_constraint: int = " +
               std::to_string(defaults.minima_per_constraint) + ", linear_solver: LinearSolver = " +
               py_enum(m, defaults.linear_solver) + ", search: " + search_like + " = " + py_enum(m, defaults.search) +
               ", threads: int = " + std::to_string(defaults.threads) + ", auto_degree: bool = " +
               py(defaults.auto_degree) + ", degree_tolerance: float = " + py(defaults.degree_tolerance) +
               ", max_degree: int = " + std::to_string(defaults.max_degree) + ", diagnose: bool = " +
               py(defaults.diagnose) + ") -> None")
                  .c_str()),
      "Raises TypeError naming the field for a wrong type; values are checked when solving.");
  field(options, "initial_x", &Options::initial_x, &to_vector, array_like,
        "Guess a_0.. for x(t); only a_4..a_n are used.");
  field(options, "initial_y", &Options::initial_y, &to_vector, array_like,
        "Guess b_0.. for y(t); only b_4..b_n are used.");
  field(options, "tolerance", &Options::tolerance, &to_float, "float", "Ipopt's tol.");
  field(options, "max_iterations", &Options::max_iterations, &to_int, "int", "Ipopt's max_iter, per local solve.");
  field(options, "max_time", &Options::max_time, &to_float, "float", "Wall-time limit of the call [s]; inf for none.");
  field(options, "verbosity", &Options::verbosity, &to_int, "int", "Ipopt's print_level, 0 to 12.");
  field(options, "minima_per_constraint", &Options::minima_per_constraint, &to_int, "int",
        "Local minima of each constraint polynomial that become NLP constraints.");
  field(options, "linear_solver", &Options::linear_solver, &to_enum<LinearSolver>, "LinearSolver",
        "Ipopt's linear solver.");
  field(options, "search", &Options::search, &to_search, search_like, "Local or global search.");
  field(options, "threads", &Options::threads, &to_int, "int", "Threads of the global search (0: one per core).");
  field(options, "auto_degree", &Options::auto_degree, &to_bool, "bool", "Raise the degree while the cost improves.");
  field(options, "degree_tolerance", &Options::degree_tolerance, &to_float, "float",
        "Relative gain below which auto_degree stops.");
  field(options, "max_degree", &Options::max_degree, &to_int, "int", "The highest degree auto_degree tries.");
  field(options, "diagnose", &Options::diagnose, &to_bool, "bool",
        "On failure, probe for plain reasons (Result.hints).");

  nb::class_<Trajectory> trajectory(m, "Trajectory", "x(t), y(t), polynomials of degree n on [0, tf] (eqs. 12-17).");
  trajectory
      .def(
          "__init__",
          [](Trajectory* self, nb::handle x, nb::handle y, nb::handle tf) {
            Eigen::VectorXd x_coeffs = to_vector(x, "x_coeffs");  // in order: the first wrong argument is named
            Eigen::VectorXd y_coeffs = to_vector(y, "y_coeffs");
            new (self) Trajectory(std::move(x_coeffs), std::move(y_coeffs), to_float(tf, "tf"));
          },
          "x_coeffs"_a.none(), "y_coeffs"_a.none(), "tf"_a.none(),
          nb::sig(("def __init__(self, x_coeffs: " + std::string(array_like) + ", y_coeffs: " + array_like +
                   ", tf: float) -> None")
                      .c_str()),
          "From coefficients in ascending powers of t (1-D arrays) and the duration tf [s].")
      .def_prop_ro("degree", &Trajectory::degree)
      .def_prop_ro("duration", &Trajectory::duration, "tf [s].")
      .def_prop_ro("x_coeffs", &Trajectory::x_coeffs, "a_0..a_n, ascending powers of t (eq. 12).", nb::rv_policy::copy)
      .def_prop_ro("y_coeffs", &Trajectory::y_coeffs, "b_0..b_n, ascending powers of t (eq. 13).", nb::rv_policy::copy);
  // The float overload is the fast path for one time and gives the stubs its 2-vector; the other
  // takes anything else, one time or many, and names t in its errors.
  const char* derivatives[][3] = {{"position", "(x, y) [m]", "Rows (x, y) [m]"},
                                  {"velocity", "(vx, vy) [m/s]", "Rows (vx, vy) [m/s]"},
                                  {"acceleration", "(ax, ay) [m/s^2]", "Rows (ax, ay) [m/s^2]"}};
  for (int k = 0; k < 3; ++k) {
    const std::string name = derivatives[k][0];
    trajectory
        .def(name.c_str(), [k](const Trajectory& t, double time) { return t.derivative(time, k); }, "t"_a,
             (std::string(derivatives[k][1]) + " at t [s].").c_str())
        .def(name.c_str(), [k](const Trajectory& t, nb::handle times) { return derivative_at(t, times, k); },
             "t"_a.none(),
             nb::sig(("def " + name + "(self, t: " + array_like + ") -> numpy.typing.NDArray[numpy.float64]").c_str()),
             (std::string(derivatives[k][2]) + " at each t [s] of a 1-D array; (2,) at a single t.").c_str());
  }
  trajectory
      .def("__repr__", [](const Trajectory& t) {
        return "Trajectory(degree=" + std::to_string(t.degree()) + ", tf=" + std::to_string(t.duration()) + ")";
      });

  nb::class_<ConstraintMargin>(m, "ConstraintMargin", "The exact worst value of one constraint over [0, tf].")
      .def_ro("name", &ConstraintMargin::name, "'obstacle i', 'velocity' or 'acceleration'.")
      .def_ro("kind", &ConstraintMargin::kind)
      .def_ro("index", &ConstraintMargin::index, "The obstacle's index; -1 for a limit.")
      .def_ro("margin", &ConstraintMargin::margin,
              "min over t of d^2 - r^2 [m^2], vmax^2 - |v|^2 [m^2/s^2] or amax^2 - |a|^2 [m^2/s^4].")
      .def_ro("scale", &ConstraintMargin::scale, "r^2, vmax^2 or amax^2.")
      .def_ro("time", &ConstraintMargin::time, "Where the minimum is taken [s].")
      .def_prop_ro("relative_margin", &ConstraintMargin::relative_margin, "margin / scale; >= 0 where it holds.")
      .def("__repr__", &repr);

  nb::class_<Certificate>(m, "Certificate", "Exact worst margins of every constraint and the boundary residual.")
      .def_ro("constraints", &Certificate::constraints)
      .def_ro("boundary_error", &Certificate::boundary_error, "Largest boundary residual relative to the problem size.")
      .def(
          "feasible",
          [](const Certificate& c, nb::handle tolerance) { return c.feasible(to_float(tolerance, "tolerance")); },
          "tolerance"_a.none() = 1e-9, nb::sig("def feasible(self, tolerance: float = 1e-09) -> bool"),
          "Every relative margin >= -tolerance.")
      .def("worst", &Certificate::worst, nb::rv_policy::reference_internal, "The constraint with the least margin.")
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
          "index"_a.none(), nb::sig("def __getitem__(self, index: int, /) -> ConstraintMargin"))
      .def("__repr__", [](const Certificate& c) {
        std::string out = "Certificate(boundary_error=" + std::to_string(c.boundary_error);
        for (const auto& item : c.constraints) out += ", " + repr(item);
        return out + ")";
      });

  nb::class_<Hint>(m, "Hint", "A plain reason why a problem failed, found only where it can be shown.")
      .def_ro("code", &Hint::code, "A stable identifier, e.g. 'distance_exceeds_vmax_tf'.")
      .def_ro("message", &Hint::message, "The reason in words.")
      .def_ro("value", &Hint::value, "The number it is about (margin, smallest tf [s], degree).")
      .def("__repr__", [](const Hint& h) { return "Hint(" + h.code + ": " + h.message + ")"; });

  nb::class_<LocalOptimum>(m, "LocalOptimum", "A distinct local optimum met by the global search.")
      .def_ro("status", &LocalOptimum::status)
      .def_ro("cost", &LocalOptimum::cost, "J (eq. 2).")
      .def_ro("trajectory", &LocalOptimum::trajectory)
      .def_ro("sides", &LocalOptimum::sides, "Per obstacle: +1 left of the motion, -1 right.")
      .def("__repr__", [](const LocalOptimum& o) {
        std::ostringstream out;
        out << "LocalOptimum(cost=" << o.cost << ", sides=[";
        for (std::size_t i = 0; i < o.sides.size(); ++i) out << (i ? ", " : "") << o.sides[i];
        out << "])";
        return out.str();
      });

  nb::class_<Result>(m, "Result", "A solve's outcome: status, trajectory, cost, certificate.")
      .def_ro("status", &Result::status)
      .def_ro("trajectory", &Result::trajectory)
      .def_ro("cost", &Result::cost, "J (eq. 2), exact.")
      .def_ro("certificate", &Result::certificate)
      .def_ro("iterations", &Result::iterations, "Ipopt iterations, summed over every local solve of the call.")
      .def_ro("solve_time", &Result::solve_time, "Wall time [s].")
      .def_ro("message", &Result::message, "Ipopt's word on how it stopped.")
      .def_ro("hints", &Result::hints, "Why the problem failed, where that can be shown.")
      .def_ro("optima", &Result::optima, "Global search: every distinct local optimum, cheapest first.")
      .def_prop_ro("success", &Result::success, "True only for status solved with a feasible certificate.")
      .def_prop_ro("x_coeffs", [](const Result& r) { return r.trajectory.x_coeffs(); }, "a_0..a_n (eq. 12).")
      .def_prop_ro("y_coeffs", [](const Result& r) { return r.trajectory.y_coeffs(); }, "b_0..b_n (eq. 13).")
      .def("__repr__", [](const Result& r) {
        std::ostringstream out;
        out << "Result(status=" << to_string(r.status) << ", cost=" << r.cost << ", iterations=" << r.iterations
            << ", solve_time=" << r.solve_time << ")";
        return out.str();
      });

  nb::class_<PaperScenario>(m, "PaperScenario", "A scenario of the paper (Table I) with its published solution.")
      .def_ro("number", &PaperScenario::number)
      .def_ro("problem", &PaperScenario::problem)
      .def_ro("published_x", &PaperScenario::published_x, "a_0..a_4 (eq. 28 or 38).")
      .def_ro("published_y", &PaperScenario::published_y, "b_0..b_4 (eq. 29 or 39).");

  m.def(
      "paper_scenario", [](nb::handle number) { return paper_scenario(to_int(number, "number")); }, "number"_a.none(),
      nb::sig("def paper_scenario(number: int) -> PaperScenario"),
      "Scenario 1 or 2 of the paper, r = 0.1, vmax = 1, amax = 1.5.");

  m.def(
      "solve",
      [](const nb::args& args, const nb::kwargs& kwargs) {
        const Arguments in("solve", {"problem", "initial_guess", "options", "search", "degree"}, 3, args, kwargs);
        Problem problem = to_instance<Problem>(in.required("problem"), "problem");
        Options o = options_or_default(in.get("options"));
        if (nb::handle v = in.get("initial_guess"); v.is_valid() && !v.is_none()) set_guess(v, o);
        if (nb::handle v = in.get("search"); v.is_valid() && !v.is_none()) o.search = to_search(v, "search");
        if (nb::handle v = in.get("degree"); v.is_valid() && !v.is_none()) set_degree(v, problem, o);
        nb::gil_scoped_release release;
        return solve(problem, o);
      },
      nb::sig(("def solve(problem: Problem, initial_guess: tuple[" + std::string(array_like) + ", " + array_like +
               "] | None = None, options: Options | None = None, *, search: typing.Literal['local', 'global'] | "
               "Search | None = None, degree: typing.Literal['auto'] | int | None = None) -> Result")
                  .c_str()),
      "Solves the reduced NLP with Ipopt (eqs. 22-25). initial_guess: (x_coeffs, y_coeffs) in ascending powers "
      "of t, only a_4.. and b_4.. are used. search: 'local', 'global' or a Search; degree: an int solves at that "
      "degree instead of problem.degree, 'auto' raises the degree from problem.degree while the cost improves. "
      "Raises TypeError or ValueError naming the field for invalid input; the outcome is in Result.status.");

  nb::class_<MinimumTime>(m, "MinimumTime", "The shortest duration found, with its certified trajectory.")
      .def_ro("tf", &MinimumTime::tf, "The smallest tf [s] found (NaN if none).")
      .def_ro("result", &MinimumTime::result, "The solve at that tf.")
      .def_ro("solves", &MinimumTime::solves, "How many tf were tried.")
      .def("__repr__", [](const MinimumTime& t) {
        return "MinimumTime(tf=" + std::to_string(t.tf) + ", solves=" + std::to_string(t.solves) + ")";
      });

  m.def(
      "minimum_time",
      [](nb::handle problem, nb::handle options, nb::handle tolerance) {
        const Problem p = to_instance<Problem>(problem, "problem");
        const Options o = options_or_default(options);
        const double relative = to_float(tolerance, "tolerance");
        nb::gil_scoped_release release;
        return minimum_time(p, o, relative);
      },
      "problem"_a.none(), "options"_a.none() = nb::none(), "tolerance"_a.none() = 1e-3,
      nb::sig("def minimum_time(problem: Problem, options: Options | None = None, tolerance: float = 0.001) -> "
              "MinimumTime"),
      "The smallest tf [s] (relative tolerance) at which the problem solves with a certified trajectory: "
      "bisection on tf, starting from problem.tf as the upper bracket. Needs vmax or amax.");

  m.def(
      "solve_many",
      [](nb::handle problems, nb::handle options, nb::handle threads) {
        const std::vector<Problem> ps = to_problems(problems);
        const Options o = options_or_default(options);
        const int n = to_int(threads, "threads");
        nb::gil_scoped_release release;
        return solve_many(ps, o, n);
      },
      "problems"_a.none(), "options"_a.none() = nb::none(), "threads"_a.none() = 0,
      nb::sig("def solve_many(problems: collections.abc.Sequence[Problem], options: Options | None = None, "
              "threads: int = 0) -> list[Result]"),
      "Solves a list of problems in parallel C++ threads (0: one per core); results in order, each identical "
      "to solve(problem, options=options).");

  // certify and trajectory_cost take (problem, trajectory), converted in order so the first wrong one is named.
  const auto of_trajectory = [](auto function) {
    return [function](nb::handle problem, nb::handle trajectory) {
      const Problem& p = to_instance<Problem>(problem, "problem");
      return function(p, to_instance<Trajectory>(trajectory, "trajectory"));
    };
  };
  m.def("certify", of_trajectory(&certify), "problem"_a.none(), "trajectory"_a.none(),
      nb::sig("def certify(problem: Problem, trajectory: Trajectory) -> Certificate"),
      "Exact worst margins of every constraint of the problem over [0, tf] for a trajectory.");
  m.def("trajectory_cost", of_trajectory(&trajectory_cost), "problem"_a.none(), "trajectory"_a.none(),
      nb::sig("def trajectory_cost(problem: Problem, trajectory: Trajectory) -> float"),
      "J (eq. 2) of a trajectory, exact.");
  m.def(
      "peak_norm",
      [](nb::handle trajectory, nb::handle k) {
        const Trajectory& t = to_instance<Trajectory>(trajectory, "trajectory");
        return peak_norm(t, to_int(k, "k"));
      },
      "trajectory"_a.none(), "k"_a.none(), nb::sig("def peak_norm(trajectory: Trajectory, k: int) -> float"),
      "max over [0, tf] of |d^k/dt^k (x, y)| [m/s^k], exact; k = 1: peak speed, k = 2: peak acceleration.");
}
