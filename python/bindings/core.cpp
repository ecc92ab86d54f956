// The Python module omnitraj._core: the C++ library's data classes and functions, numpy in and out.
#include <omnitraj/omnitraj.hpp>

#include <nanobind/eigen/dense.h>
#include <nanobind/nanobind.h>
#include <nanobind/stl/optional.h>
#include <nanobind/stl/string.h>
#include <nanobind/stl/tuple.h>
#include <nanobind/stl/vector.h>

#include <sstream>

namespace nb = nanobind;
using namespace nb::literals;
using namespace omnitraj;

namespace {

// (x, y, vx, vy), or (x, y) for a state at rest.
Eigen::Vector4d state_from(const std::vector<double>& values, const char* field) {
  if (values.size() != 2 && values.size() != 4)
    throw InvalidInput(field, "expected (x, y, vx, vy) or (x, y), got " + std::to_string(values.size()) + " values");
  Eigen::Vector4d state = Eigen::Vector4d::Zero();
  for (std::size_t i = 0; i < values.size(); ++i) state(static_cast<Eigen::Index>(i)) = values[i];
  return state;
}

std::vector<Obstacle> obstacles_from(const std::vector<std::vector<double>>& rows) {
  std::vector<Obstacle> obstacles;
  for (std::size_t i = 0; i < rows.size(); ++i) {
    if (rows[i].size() != 3)
      throw InvalidInput("obstacles[" + std::to_string(i) + "]",
                         "expected (x, y, radius), got " + std::to_string(rows[i].size()) + " values");
    obstacles.push_back({rows[i][0], rows[i][1], rows[i][2]});
  }
  return obstacles;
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

  nb::class_<Obstacle>(m, "Obstacle", "A circular obstacle: centre (x, y) [m] and radius [m] (eq. 11).")
      .def(nb::init<>())
      .def("__init__", [](Obstacle* o, double x, double y, double radius) { new (o) Obstacle{x, y, radius}; },
           "x"_a, "y"_a, "radius"_a)
      .def_rw("x", &Obstacle::x)
      .def_rw("y", &Obstacle::y)
      .def_rw("radius", &Obstacle::radius)
      .def("__repr__", [](const Obstacle& o) {
        std::ostringstream out;
        out << "Obstacle(x=" << o.x << ", y=" << o.y << ", radius=" << o.radius << ")";
        return out.str();
      });

  nb::class_<Problem>(m, "Problem", "The paper's optimal control problem (eqs. 2-7) over polynomials of a degree.")
      .def(
          "__init__",
          [](Problem* self, const std::vector<double>& start, const std::vector<double>& goal, double tf,
             const std::vector<std::vector<double>>& obstacles, std::optional<double> vmax, std::optional<double> amax,
             std::optional<Eigen::Matrix4d> Q, std::optional<Eigen::Matrix2d> R, int degree) {
            Problem p;
            p.start = state_from(start, "start");
            p.goal = state_from(goal, "goal");
            p.tf = tf;
            p.obstacles = obstacles_from(obstacles);
            p.vmax = vmax.value_or(no_limit);
            p.amax = amax.value_or(no_limit);
            if (Q) p.Q = *Q;
            if (R) p.R = *R;
            p.degree = degree;
            validate(p);
            new (self) Problem(std::move(p));
          },
          nb::kw_only(), "start"_a = std::vector<double>{0, 0, 0, 0}, "goal"_a, "tf"_a,
          "obstacles"_a = std::vector<std::vector<double>>{}, "vmax"_a = nb::none(), "amax"_a = nb::none(),
          "Q"_a = nb::none(), "R"_a = nb::none(), "degree"_a = 4,
          "start, goal: (x, y, vx, vy) [m, m/s] or (x, y) at rest; tf [s]; obstacles: (x, y, radius) [m]; "
          "vmax [m/s], amax [m/s^2]: None for no limit; Q (4x4), R (2x2): weights of eq. 2; degree n >= 4. "
          "Raises ValueError naming the field for invalid input.")
      .def_rw("start", &Problem::start, "State (x, y, vx, vy) at t = 0 (eq. 3).")
      .def_rw("goal", &Problem::goal, "State (x, y, vx, vy) at t = tf (eq. 4).")
      .def_rw("tf", &Problem::tf, "Duration [s].")
      .def_rw("obstacles", &Problem::obstacles, "Circular obstacles (eq. 11).")
      .def_rw("vmax", &Problem::vmax, "Speed limit [m/s] (eq. 6); inf for none.")
      .def_rw("amax", &Problem::amax, "Acceleration limit [m/s^2] (eq. 7); inf for none.")
      .def_rw("Q", &Problem::Q, "State weight, symmetric PSD (eq. 2).")
      .def_rw("R", &Problem::R, "Control weight, symmetric PD (eq. 2).")
      .def_rw("degree", &Problem::degree, "Polynomial degree n (eqs. 12-13).")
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
  nb::class_<Options>(m, "Options", "How to solve; every field has a default.")
      .def(
          "__init__",
          [](Options* o, double tolerance, int max_iterations, double max_time, int verbosity, int minima_per_constraint,
             LinearSolver linear_solver, Search search, int threads, bool auto_degree, double degree_tolerance,
             int max_degree, bool diagnose) {
            new (o) Options{};
            o->tolerance = tolerance;
            o->max_iterations = max_iterations;
            o->max_time = max_time;
            o->verbosity = verbosity;
            o->minima_per_constraint = minima_per_constraint;
            o->linear_solver = linear_solver;
            o->search = search;
            o->threads = threads;
            o->auto_degree = auto_degree;
            o->degree_tolerance = degree_tolerance;
            o->max_degree = max_degree;
            o->diagnose = diagnose;
          },
          nb::kw_only(), "tolerance"_a = defaults.tolerance, "max_iterations"_a = defaults.max_iterations,
          "max_time"_a = defaults.max_time,
          "verbosity"_a = defaults.verbosity, "minima_per_constraint"_a = defaults.minima_per_constraint,
          "linear_solver"_a = defaults.linear_solver, "search"_a = defaults.search, "threads"_a = defaults.threads,
          "auto_degree"_a = defaults.auto_degree, "degree_tolerance"_a = defaults.degree_tolerance,
          "max_degree"_a = defaults.max_degree, "diagnose"_a = defaults.diagnose)
      .def_rw("initial_x", &Options::initial_x, "Guess a_0.. for x(t); only a_4..a_n are used.")
      .def_rw("initial_y", &Options::initial_y, "Guess b_0.. for y(t); only b_4..b_n are used.")
      .def_rw("tolerance", &Options::tolerance, "Ipopt's tol.")
      .def_rw("max_iterations", &Options::max_iterations, "Ipopt's max_iter, per local solve.")
      .def_rw("max_time", &Options::max_time, "Wall-time limit of the call [s]; inf for none.")
      .def_rw("verbosity", &Options::verbosity, "Ipopt's print_level, 0 to 12.")
      .def_rw("minima_per_constraint", &Options::minima_per_constraint,
              "Local minima of each constraint polynomial that become NLP constraints.")
      .def_rw("linear_solver", &Options::linear_solver, "Ipopt's linear solver.")
      .def_rw("search", &Options::search, "Local or global search.")
      .def_rw("threads", &Options::threads, "Threads of the global search (0: one per core).")
      .def_rw("auto_degree", &Options::auto_degree, "Raise the degree while the cost improves.")
      .def_rw("degree_tolerance", &Options::degree_tolerance, "Relative gain below which auto_degree stops.")
      .def_rw("max_degree", &Options::max_degree, "The highest degree auto_degree tries.")
      .def_rw("diagnose", &Options::diagnose, "On failure, probe for plain reasons (Result.hints).");

  nb::class_<Trajectory>(m, "Trajectory", "x(t), y(t), polynomials of degree n on [0, tf] (eqs. 12-17).")
      .def(nb::init<Eigen::VectorXd, Eigen::VectorXd, double>(), "x_coeffs"_a, "y_coeffs"_a, "tf"_a,
           "From coefficients in ascending powers of t and the duration tf [s].")
      .def_prop_ro("degree", &Trajectory::degree)
      .def_prop_ro("duration", &Trajectory::duration, "tf [s].")
      .def_prop_ro("x_coeffs", &Trajectory::x_coeffs, "a_0..a_n, ascending powers of t (eq. 12).", nb::rv_policy::copy)
      .def_prop_ro("y_coeffs", &Trajectory::y_coeffs, "b_0..b_n, ascending powers of t (eq. 13).", nb::rv_policy::copy)
      .def("position", nb::overload_cast<double>(&Trajectory::position, nb::const_), "t"_a, "(x, y) [m] at t [s].")
      .def("position", nb::overload_cast<const Eigen::Ref<const Eigen::VectorXd>&>(&Trajectory::position, nb::const_),
           "t"_a, "Rows (x, y) [m] at each t [s].")
      .def("velocity", nb::overload_cast<double>(&Trajectory::velocity, nb::const_), "t"_a, "(vx, vy) [m/s] at t [s].")
      .def("velocity", nb::overload_cast<const Eigen::Ref<const Eigen::VectorXd>&>(&Trajectory::velocity, nb::const_),
           "t"_a, "Rows (vx, vy) [m/s] at each t [s].")
      .def("acceleration", nb::overload_cast<double>(&Trajectory::acceleration, nb::const_), "t"_a,
           "(ax, ay) [m/s^2] at t [s].")
      .def("acceleration",
           nb::overload_cast<const Eigen::Ref<const Eigen::VectorXd>&>(&Trajectory::acceleration, nb::const_), "t"_a,
           "Rows (ax, ay) [m/s^2] at each t [s].")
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
      .def("feasible", &Certificate::feasible, "tolerance"_a = 1e-9, "Every relative margin >= -tolerance.")
      .def("worst", &Certificate::worst, nb::rv_policy::reference_internal, "The constraint with the least margin.")
      .def("__len__", [](const Certificate& c) { return c.constraints.size(); })
      .def("__getitem__", [](const Certificate& c, std::size_t i) {
            if (i >= c.constraints.size()) throw nb::index_error();
            return c.constraints[i];
          })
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
      .def_ro("iterations", &Result::iterations, "Ipopt iterations.")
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

  m.def("paper_scenario", &paper_scenario, "number"_a, "Scenario 1 or 2 of the paper, r = 0.1, vmax = 1, amax = 1.5.");

  m.def(
      "solve",
      [](const Problem& problem, std::optional<std::tuple<Eigen::VectorXd, Eigen::VectorXd>> initial_guess,
         std::optional<Options> options, std::optional<std::string> search, std::optional<std::string> degree) {
        Options o = options.value_or(Options{});
        if (initial_guess) std::tie(o.initial_x, o.initial_y) = *initial_guess;
        if (search) {
          if (*search != "local" && *search != "global") throw InvalidInput("search", "must be 'local' or 'global'");
          o.search = *search == "global" ? Search::global : Search::local;
        }
        if (degree) {
          if (*degree != "auto") throw InvalidInput("degree", "must be 'auto' (set Problem.degree for a fixed degree)");
          o.auto_degree = true;
        }
        nb::gil_scoped_release release;
        return solve(problem, o);
      },
      "problem"_a, "initial_guess"_a = nb::none(), "options"_a = nb::none(), nb::kw_only(), "search"_a = nb::none(),
      "degree"_a = nb::none(),
      "Solves the reduced NLP with Ipopt (eqs. 22-25). initial_guess: (x_coeffs, y_coeffs) in ascending powers "
      "of t, only a_4.. and b_4.. are used. search: 'local' or 'global'; degree: 'auto' raises the degree from "
      "problem.degree while the cost improves. Raises ValueError for invalid input; the outcome is in "
      "Result.status.");

  nb::class_<MinimumTime>(m, "MinimumTime", "The shortest duration found, with its certified trajectory.")
      .def_ro("tf", &MinimumTime::tf, "The smallest tf [s] found (NaN if none).")
      .def_ro("result", &MinimumTime::result, "The solve at that tf.")
      .def_ro("solves", &MinimumTime::solves, "How many tf were tried.")
      .def("__repr__", [](const MinimumTime& t) {
        return "MinimumTime(tf=" + std::to_string(t.tf) + ", solves=" + std::to_string(t.solves) + ")";
      });

  m.def("minimum_time", &minimum_time, "problem"_a, "options"_a = Options{}, "tolerance"_a = 1e-3,
        nb::call_guard<nb::gil_scoped_release>(),
        "The smallest tf [s] (relative tolerance) at which the problem solves with a certified trajectory: "
        "bisection on tf, starting from problem.tf as the upper bracket. Needs vmax or amax.");

  m.def("solve_many", &solve_many, "problems"_a, "options"_a = Options{}, "threads"_a = 0,
        nb::call_guard<nb::gil_scoped_release>(),
        "Solves a list of problems in parallel C++ threads (0: one per core); results in order, each identical "
        "to solve(problem, options=options).");

  m.def("certify", &certify, "problem"_a, "trajectory"_a,
        "Exact worst margins of every constraint of the problem over [0, tf] for a trajectory.");
  m.def("trajectory_cost", &trajectory_cost, "problem"_a, "trajectory"_a, "J (eq. 2) of a trajectory, exact.");
  m.def("peak_norm", &peak_norm, "trajectory"_a, "k"_a,
        "max over [0, tf] of |d^k/dt^k (x, y)| [m/s^k], exact; k = 1: peak speed, k = 2: peak acceleration.");
}
