// Obstacle and Problem, from their field tables (fields.hpp).
#include "bindings.hpp"
#include "fields.hpp"

#include <omnitraj/omnitraj.hpp>

namespace omnitraj::python {
namespace {

inline constexpr std::array obstacle_fields{
    field<&Obstacle::x, to_float>("x", Kind::number, "Centre x at t = 0 [m] (eq. 11).", true),
    field<&Obstacle::y, to_float>("y", Kind::number, "Centre y at t = 0 [m] (eq. 11).", true),
    field<&Obstacle::radius, to_float>("radius", Kind::number, "Radius at t = 0 [m] (eq. 11).", true),
    field<&Obstacle::vx, to_float>("vx", Kind::number, "Centre velocity x [m/s]."),
    field<&Obstacle::vy, to_float>("vy", Kind::number, "Centre velocity y [m/s]."),
    field<&Obstacle::growth, to_float>("growth", Kind::number, "How fast the radius grows [m/s], >= 0."),
    field<&Obstacle::growth_until, to_limit>("growth_until", Kind::limit,
                                             "Until when the radius grows [s], >= 0, then holds; None: over all of tf."),
    field<&Obstacle::path, to_path>("path", Kind::path, "The path the centre follows (Obstacle.following), or None."),
};

inline constexpr std::array wall_fields{
    field<&Wall::x1, to_float>("x1", Kind::number, "First end x [m].", true),
    field<&Wall::y1, to_float>("y1", Kind::number, "First end y [m].", true),
    field<&Wall::x2, to_float>("x2", Kind::number, "Second end x [m].", true),
    field<&Wall::y2, to_float>("y2", Kind::number, "Second end y [m].", true),
    field<&Wall::clearance, to_float>("clearance", Kind::number, "Distance the robot's centre keeps [m] (plus its radius).", true),
};

inline constexpr std::array heading_fields{
    field<&Heading::start, to_float>("start", Kind::number, "theta at t = 0 [rad]."),
    field<&Heading::goal, to_float>("goal", Kind::number, "theta to face at t = tf [rad], by the shorter turn (plus winding turns)."),
    field<&Heading::start_rate, to_float>("start_rate", Kind::number, "omega = theta' at t = 0 [rad/s]."),
    field<&Heading::goal_rate, to_float>("goal_rate", Kind::number, "omega at t = tf [rad/s]."),
    field<&Heading::winding, to_int>("winding", Kind::integer, "Full turns added to the shorter one (their sign: the direction)."),
    field<&Heading::omega_max, to_limit>("omega_max", Kind::limit, "Turn rate limit |omega| <= omega_max [rad/s]; None: no limit."),
    field<&Heading::alpha_max, to_limit>("alpha_max", Kind::limit, "Turn acceleration limit |alpha| <= alpha_max [rad/s^2]; None: no limit."),
    field<&Heading::rate_weight, to_float>("rate_weight", Kind::number, "Weight of omega^2 in J_theta = 1/2 int (w_rate omega^2 + w_alpha alpha^2) dt, >= 0."),
    field<&Heading::acceleration_weight, to_float>("acceleration_weight", Kind::number, "Weight of alpha^2 in J_theta, > 0."),
    field<&Heading::wheel_speed_max, to_limit>("wheel_speed_max", Kind::limit,
                                               "Rim speed limit of every wheel: |v| + base_radius |omega| <= it [m/s]; None: no limit."),
    field<&Heading::base_radius, to_float>("base_radius", Kind::number, "Radius of the circle the wheels sit on [m], >= 0."),
    field<&Heading::wheel_angles, to_numbers>("wheel_angles", Kind::numbers,
                                              "A constant heading's wheel layout: angles [rad] on the base circle, each limited exactly; empty: any layout."),
    field<&Heading::plan, to_path>("plan", Kind::path, "A given theta(t) (a Trajectory whose x(t) is theta) the path is planned for; None: solve plans it."),
};

inline constexpr std::array problem_fields{
    field<&Problem::start, to_state>("start", Kind::state, "State (x, y, vx, vy) at t = 0 [m, m/s] (eq. 3); (x, y): at rest."),
    field<&Problem::goal, to_state>("goal", Kind::state, "State (x, y, vx, vy) at t = tf [m, m/s] (eq. 4); (x, y): at rest.",
                                    true),
    field<&Problem::tf, to_float>("tf", Kind::number, "Duration tf [s].", true),
    field<&Problem::obstacles, to_obstacles>("obstacles", Kind::obstacles, "Circles to stay out of at every t, static or moving (eq. 11)."),
    field<&Problem::walls, to_walls>("walls", Kind::walls, "Segments to keep clear of at every t."),
    field<&Problem::bounds, to_bounds>("bounds", Kind::bounds, "(xmin, ymin, xmax, ymax) [m] the centre stays in; None: none."),
    field<&Problem::vmax, to_limit>("vmax", Kind::limit, "Speed limit |v| <= vmax [m/s] (eq. 6); None: no limit."),
    field<&Problem::amax, to_limit>("amax", Kind::limit, "Acceleration limit |a| <= amax [m/s^2] (eq. 7); None: no limit."),
    field<&Problem::Q, to_weight<4>>("Q", Kind::matrix, "State weight in J, symmetric PSD (eq. 2); None: I4 (eq. 8)."),
    field<&Problem::R, to_weight<2>>("R", Kind::matrix, "Control weight in J, symmetric PD (eq. 2); None: I2 (eq. 8)."),
    field<&Problem::degree, to_int>("degree", Kind::integer, "Polynomial degree n of x(t) and y(t) (eqs. 12-13)."),
    field<&Problem::robot_radius, to_float>("robot_radius", Kind::number, "The robot's radius [m]: obstacles grow by it."),
    field<&Problem::start_acceleration, to_vector2_or_none>("start_acceleration", Kind::vector2_or_none,
                                                            "Acceleration at t = 0 [m/s^2]; None: free."),
    field<&Problem::goal_acceleration, to_vector2_or_none>("goal_acceleration", Kind::vector2_or_none,
                                                           "Acceleration at t = tf [m/s^2]; None: free."),
    field<&Problem::free_goal_position, to_bool>("free_goal_position", Kind::boolean,
                                                 "The end position is the plan's to choose: goal's (x, y) is not imposed, "
                                                 "only its velocity (a stop anywhere clear of the shapes)."),
    field<&Problem::heading, to_heading>("heading", Kind::heading,
                                         "The robot's heading theta(t), planned and certified with its limits and the wheels' (Heading); None: none."),
    Field<Problem>{"segments", Kind::segments,
                   "Pieces of the trajectory: 1 (one polynomial), K (a route of K, degree >= 5) or 'auto' (as the way needs).",
                   [](const Problem& p) {
                     return p.segments == Problem::automatic_segments ? nb::object(nb::str("auto")) : nb::object(nb::int_(p.segments));
                   },
                   [](Problem& p, nb::handle value, const char* f) { p.segments = to_segments(value, f); }},
};

}  // namespace

void bind_problem(nb::module_& m) {
  nb::class_<Obstacle> obstacle(m, "Obstacle",
                                "A circular obstacle, static or moving: centre (x + vx t, y + vy t), radius + growth min(t, growth_until); a frozen value.");
  def_fields<Obstacle, obstacle_fields>(obstacle, /*frozen=*/true, /*positional=*/5);
  obstacle.def_static(
      "following",
      [](nb::handle trajectory, nb::handle radius) {
        return Obstacle::following(to_instance<Trajectory>(trajectory, "trajectory"), to_float(radius, "radius"));
      },
      nb::arg("trajectory").none(), nb::arg("radius").none(),
      nb::sig("def following(trajectory: Trajectory, radius: float) -> Obstacle"),
      "An obstacle whose centre follows a trajectory (past its duration, its end state continued).");

  nb::class_<Wall> wall(m, "Wall", "A segment the robot's centre keeps clearance (plus its radius) away from; a frozen value.");
  def_fields<Wall, wall_fields>(wall, /*frozen=*/true, /*positional=*/5);

  nb::class_<Heading> heading(m, "Heading",
                              "The robot's heading theta(t) [rad]: its boundary angles and rates, limits, cost weights and the wheels' rim "
                              "speed limit; a frozen value.");
  def_fields<Heading, heading_fields>(heading, /*frozen=*/true, /*positional=*/2);

  nb::class_<Problem> problem(m, "Problem", "The optimal control problem of the paper (eqs. 2-7) at a polynomial degree.");
  def_fields<Problem, problem_fields>(problem, /*frozen=*/false, 0, [](const Problem& p) { validate(p); });
  problem.def("validate", [](const Problem& p) { validate(p); }, "Raises InvalidInput naming the first invalid field.")
      .def_prop_ro("min_degree", &Problem::min_degree, "The lowest degree the boundary conditions allow: 4, +1 per boundary acceleration.");
  // The scenario format lives in omnitraj.scenario, which reads this class's _fields.
  problem.def(
      "to_json", [](nb::handle self, int indent) { return nb::module_::import_("omnitraj.scenario").attr("problem_to_json")(self, indent); },
      nb::arg("indent") = 2, nb::sig("def to_json(self, indent: int = 2) -> str"), "The problem as scenario JSON (omnitraj.scenario).");
  problem.def_static(
      "from_json", [](nb::handle data) { return nb::module_::import_("omnitraj.scenario").attr("problem_from_json")(data); },
      nb::arg("data"), nb::sig("def from_json(data: str | bytes | dict[str, typing.Any]) -> Problem"),
      "The problem of scenario JSON text or a parsed dict (omnitraj.scenario).");
}

}  // namespace omnitraj::python
