// Engine, LinearSolver, Search and Options, from Options' field table (fields.hpp).
#include "bindings.hpp"
#include "fields.hpp"

#include <omnitraj/omnitraj.hpp>

namespace omnitraj::python {
namespace {

inline constexpr std::array options_fields{
    field<&Options::engine, to_enum<Engine>>("engine", Kind::enumeration,
                                            "The local NLP engine: 'auto' (the SQP, Ipopt where it does not solve), 'sqp' or 'ipopt'."),
    field<&Options::tolerance, to_float>("tolerance", Kind::number, "The engines' convergence tolerance (Ipopt's tol), > 0."),
    field<&Options::max_iterations, to_int>("max_iterations", Kind::integer, "The iteration limit of each local solve, >= 0."),
    field<&Options::max_time, to_limit>("max_time", Kind::limit, "Wall-time limit of the whole call [s]; None: no limit."),
    field<&Options::verbosity, to_int>("verbosity", Kind::integer, "Ipopt's print_level, 0 (silent) to 12."),
    field<&Options::minima_per_constraint, to_int>("minima_per_constraint", Kind::integer,
                                                  "Local minima of each constraint polynomial that become NLP constraints, >= 1."),
    field<&Options::linear_solver, to_enum<LinearSolver>>("linear_solver", Kind::enumeration, "Ipopt's linear solver."),
    field<&Options::search, to_enum<Search>>("search", Kind::enumeration, "Local or global search."),
    field<&Options::portfolio, to_bool>("portfolio", Kind::boolean,
                                       "Where the first rung (the guess, or the default starts) does not certify, go on "
                                       "through solve's further rungs; False: the first alone."),
    field<&Options::search_threads, to_int>("search_threads", Kind::integer,
                                           "Threads of the global search's parallel local solves (0: one per core)."),
    field<&Options::auto_degree, to_bool>("auto_degree", Kind::boolean,
                                         "Raise the degree from Problem.degree while the cost improves."),
    field<&Options::degree_tolerance, to_float>("degree_tolerance", Kind::number,
                                               "Relative improvement of J below which auto_degree stops, > 0."),
    field<&Options::max_auto_degree, to_int>("max_auto_degree", Kind::integer, "The highest degree auto_degree tries."),
    field<&Options::diagnose, to_bool>("diagnose", Kind::boolean, "On failure, probe for plain reasons (Result.hints)."),
    field<&Options::diagnosis_time, to_float>("diagnosis_time", Kind::number, "Wall-time budget of those probes [s], > 0."),
};

}  // namespace

void bind_options(nb::module_& m) {
  nb::enum_<Engine> engine(m, "Engine", "The local NLP engine; also given by name, 'auto', 'sqp' or 'ipopt'.");
  engine.value("auto", Engine::automatic, "The SQP within sqp_size_limit, Ipopt where it fails numerically and beyond.")
      .value("sqp", Engine::sqp, "omnitraj's own dense SQP: exact Hessians, no allocation per iteration.")
      .value("ipopt", Engine::ipopt, "Ipopt with exact derivatives.");
  named(engine);
  m.attr("automatic_sqp_iterations") = automatic_sqp_iterations;
  m.attr("sqp_size_limit") = sqp_size_limit;

  nb::enum_<LinearSolver> linear_solver(m, "LinearSolver", "The linear solver Ipopt factorizes its KKT systems with.");
  linear_solver.value("automatic", LinearSolver::automatic, "Dense up to dense_size_limit variables plus constraints, MUMPS beyond.")
      .value("dense", LinearSolver::dense, "Dense Bunch-Kaufman behind Ipopt's MA27 interface; reentrant.")
      .value("mumps", LinearSolver::mumps, "Debian Ipopt's MUMPS; solves with it are serialized.");
  named(linear_solver);
  m.attr("dense_size_limit") = dense_size_limit;

  nb::enum_<Search> search(m, "Search", "Which optimum to look for; also given by name, 'local' or 'global'.");
  search.value("local", Search::local, "One local optimum.")
      .value("global_", Search::global, "Branch and bound over the sides the obstacles are passed on.");
  named(search);

  nb::class_<Options> options(m, "Options", "How to solve; every field has a default that suits the paper's problems.");
  def_fields<Options, options_fields>(options, /*frozen=*/false, 0, nullptr,
                                      {{"threads", "search_threads"}, {"max_degree", "max_auto_degree"}});
}

}  // namespace omnitraj::python
