// The library's functions: solve, solve_many, minimum_time, certify, trajectory_cost, peak_norm,
// paper_scenario. Each converts its arguments in order (the first wrong one is named) and releases
// the GIL while it solves.
#include "bindings.hpp"
#include "calls.hpp"

#include <omnitraj/omnitraj.hpp>

#include <nanobind/eigen/dense.h>
#include <nanobind/stl/string.h>
#include <nanobind/stl/vector.h>

#include <optional>

namespace omnitraj::python {
namespace {

const char* const problem_type = "Problem";
const char* const options_type = "Options | None";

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

// initial_guess=: a Trajectory, a Result (its trajectory) or (x_coeffs, y_coeffs) in ascending
// powers of t over the problem's tf; both empty is no guess.
std::optional<Trajectory> to_guess(nb::handle value, const Problem& problem) {
  if (nb::isinstance<Trajectory>(value)) return nb::cast<Trajectory>(value);
  if (nb::isinstance<Result>(value)) return nb::cast<const Result&>(value).trajectory;
  if (is_str(value) || !PySequence_Check(value.ptr()))
    type_error("initial_guess", "expected a Trajectory, a Result or (x_coeffs, y_coeffs), got " + type_of(value));
  if (nb::len(value) != 2)
    throw InvalidInput("initial_guess", "expected (x_coeffs, y_coeffs), got " + how_many(nb::len(value)));
  Eigen::VectorXd x = to_vector(value[0], "initial_x");
  Eigen::VectorXd y = to_vector(value[1], "initial_y");
  validate_guess(x, y, problem);
  if (x.size() == 0) return std::nullopt;
  return Trajectory(std::move(x), std::move(y), problem.tf);
}

Options options_or_default(nb::handle value) { return value.is_none() ? Options{} : to_instance<Options>(value, "options"); }

std::vector<Problem> to_problems(nb::handle value) {
  if (is_str(value) || !PySequence_Check(value.ptr()))
    type_error("problems", "expected a list of omnitraj.Problem, got " + type_of(value));
  std::vector<Problem> problems;
  for (std::size_t i = 0; i < nb::len(value); ++i)
    problems.push_back(to_instance<Problem>(value[i], "problems[" + std::to_string(i) + "]"));
  return problems;
}

}  // namespace

void bind_functions(nb::module_& m) {
  const nb::object none = nb::none();
  def_function<6>(
      m, "solve",
      {{"problem", problem_type, {}},
       {"initial_guess", "Trajectory | Result | tuple[numpy.typing.ArrayLike, numpy.typing.ArrayLike] | None", none},
       {"options", options_type, none},
       {"search", "typing.Literal['local', 'global'] | Search | None", none},
       {"degree", "typing.Literal['auto'] | int | None", none},
       {"engine", "typing.Literal['auto', 'sqp', 'ipopt'] | Engine | None", none}},
      3, "Result",
      "Solves the reduced NLP (eqs. 22-25) with exact derivatives by a portfolio of local solves within "
      "Options.max_time, cheapest first: from initial_guess (a Trajectory, a Result, or (x_coeffs, y_coeffs) "
      "of which a_4.. and b_4.. are used), the default starting points, ways through space and time, other "
      "sides, Ipopt, the global search (Result.engine and Result.start say which certified); "
      "search: 'local' or 'global'; degree: an int for this solve, or 'auto' to raise it while the cost "
      "improves; engine: 'auto' (the SQP, Ipopt where it does not solve), 'sqp' or 'ipopt'. Misuse raises "
      "TypeError or InvalidInput naming the field; the outcome is Result.status.",
      [](const std::vector<nb::object>& v) {
        Problem problem = to_instance<Problem>(v[0], "problem");
        Options options = options_or_default(v[2]);
        if (!v[3].is_none()) options.search = to_enum<Search>(v[3], "search");
        if (!v[4].is_none()) set_degree(v[4], problem, options);
        if (!v[5].is_none()) options.engine = to_enum<Engine>(v[5], "engine");
        const std::optional<Trajectory> guess = v[1].is_none() ? std::nullopt : to_guess(v[1], problem);
        nb::gil_scoped_release release;
        return guess ? solve(problem, options, *guess) : solve(problem, options);
      });

  def_function<3>(
      m, "solve_many",
      {{"problems", "collections.abc.Sequence[Problem]", {}}, {"options", options_type, none}, {"threads", "int", nb::int_(0)}},
      3, "list[Result]",
      "Solves every problem with the same options on C++ threads (0: one per core); results in order, each "
      "identical to solve(problem, options=options).",
      [](const std::vector<nb::object>& v) {
        const std::vector<Problem> problems = to_problems(v[0]);
        const Options options = options_or_default(v[1]);
        const int threads = to_int(v[2], "threads");
        nb::gil_scoped_release release;
        return solve_many(problems, options, threads);
      });

  def_function<3>(
      m, "minimum_time",
      {{"problem", problem_type, {}}, {"options", options_type, none}, {"tf_tolerance", "float", nb::float_(1e-3)}}, 3,
      "MinimumTime",
      "The smallest tf [s] (relative tf_tolerance) at which the problem solves with a certified trajectory: "
      "bisection on tf from problem.tf as the first upper bracket. Needs vmax or amax.",
      [](const std::vector<nb::object>& v) {
        const Problem problem = to_instance<Problem>(v[0], "problem");
        const Options options = options_or_default(v[1]);
        const double tolerance = to_float(v[2], "tf_tolerance");
        nb::gil_scoped_release release;
        return minimum_time(problem, options, tolerance);
      },
      {{"tolerance", "tf_tolerance"}});

  def_function<2>(m, "certify", {{"problem", problem_type, {}}, {"trajectory", "Trajectory", {}}}, 2, "Certificate",
                  "Exact worst margins of every constraint of the problem over [0, tf] for a trajectory.",
                  [](const std::vector<nb::object>& v) {
                    const Problem& p = to_instance<Problem>(v[0], "problem");
                    return certify(p, to_instance<Trajectory>(v[1], "trajectory"));
                  });
  def_function<2>(m, "trajectory_cost", {{"problem", problem_type, {}}, {"trajectory", "Trajectory", {}}}, 2, "float",
                  "J (eq. 2) of a trajectory for the problem's weights, exact.", [](const std::vector<nb::object>& v) {
                    const Problem& p = to_instance<Problem>(v[0], "problem");
                    return trajectory_cost(p, to_instance<Trajectory>(v[1], "trajectory"));
                  });
  def_function<2>(m, "peak_norm", {{"trajectory", "Trajectory", {}}, {"k", "int", {}}}, 2, "float",
                  "max over [0, tf] of |d^k/dt^k (x, y)| [m/s^k], exact; k = 1: peak speed, k = 2: peak acceleration.",
                  [](const std::vector<nb::object>& v) {
                    const Trajectory& t = to_instance<Trajectory>(v[0], "trajectory");
                    return peak_norm(t, to_int(v[1], "k"));
                  });
  def_function<1>(m, "paper_scenario", {{"number", "int", {}}}, 1, "PaperScenario",
                  "Scenario 1 or 2 of the paper (Table I), r = 0.1, vmax = 1, amax = 1.5, with the published solution.",
                  [](const std::vector<nb::object>& v) { return paper_scenario(to_int(v[0], "number")); });
}

}  // namespace omnitraj::python
