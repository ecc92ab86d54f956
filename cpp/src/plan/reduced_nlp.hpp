#pragma once

#include <omnitraj/trajectory/constraint.hpp>
#include <omnitraj/trajectory/extrema.hpp>
#include <omnitraj/trajectory/problem.hpp>
#include <omnitraj/trajectory/trajectory.hpp>

#include <Eigen/Core>

#include <algorithm>
#include <utility>
#include <vector>

namespace omnitraj::detail {

/// How far below zero a slot (in distance form, relative) may be at an engine's converged point:
/// room below the certificate's feasibility_tolerance (relative to r^2, about twice the relative
/// distance) for rounding.
inline constexpr double slot_tolerance = 1e-10;

/// ReducedNlp::evaluate's Skip::slack: a constraint counts as slack where its Chebyshev lower bound
/// is at least this part of its scale (a clearance of at least 12% of the radius, 88% of a limit).
inline constexpr double slack_bound = 0.25;
/// What ReducedNlp::evaluate may leave out, proven by a bound: nothing, the constraints proven
/// slack (slack_bound), or every constraint proven met (a point's violation alone).
enum class Skip { none, slack, met };

/// A point the path should pass through at a normalized time: (tau, point [m]).
using Anchor = std::pair<double, Eigen::Vector2d>;

/// The items (their indices into the problem's obstacles and walls) a piece of a route is
/// constrained by in its NLP; the certificate judges every item regardless.
struct Items {
  std::vector<int> obstacles, walls;
};

/// The reduced NLP (paper eqs. 18-25). Each axis is p(tau) = h(tau) + tau^a (1 - tau)^b q(tau) in
/// tau = t / tf, with a = 2 (3 where the start acceleration is given) and b likewise at the goal:
/// h is the Hermite polynomial of degree a + b - 1 that meets the boundary conditions of the axis,
/// and the second term meets their homogeneous form for every q of degree n - a - b. With a free goal
/// position (Problem::free_goal_position) h's value at tau = 1 is a variable of its own, after q's.
/// The variables z are the Chebyshev coefficients of q for x, then for y [m]: the same affine space as the paper's free
/// a_4..a_n, b_4..b_n (one invertible linear change of variables), in a basis that stays well
/// conditioned at high degree. The cost is the exact quadratic 1/2 z'Hz + g'z + c. Constraints are "slots": values of a
/// constraint polynomial at its lowest local minima (and at the ends where the boundary conditions
/// leave it free), in distance form: (d - r) / r, (vmax - |v|) / vmax, (amax - |a|) / amax.
///
/// A route is several such pieces one after the other, each of the problem's degree in its own
/// normalized time: the states where they join (position, velocity and acceleration, and jerk
/// from degree 7) are variables too, each piece's h the Hermite polynomial of its ends' values,
/// so the pieces join exactly for every z; the cost is the pieces' sum; each piece's slots are its
/// own constraints' in its time window (time_window), of the items it is given.
///
/// The constructor allocates everything; evaluate() and the accessors do not allocate.
class ReducedNlp {
 public:
  /// One polynomial over [0, tf].
  ReducedNlp(Problem problem, int minima_per_constraint);
  /// A route of pieces of the given durations [s] (summing to tf; at least two), piece k
  /// constrained by the items near[k] and by the bounds and limits (degree >= 5: the joins take
  /// three conditions at each end).
  ReducedNlp(Problem problem, const std::vector<double>& durations, const std::vector<Items>& near,
             int minima_per_constraint);

  /// The problem the NLP was formed from.
  const Problem& problem() const { return problem_; }
  int num_free() const { return 2 * columns_; }
  int num_slots() const { return static_cast<int>(slots_.size()); }
  int num_pieces() const { return static_cast<int>(pieces_.size()); }
  /// The constraints (constraint.hpp: obstacles, walls, bound sides, limits; of each piece in
  /// turn), whose slots are contiguous: constraint j has the slots first_slot(j) to
  /// first_slot(j + 1) - 1.
  int num_constraints() const { return static_cast<int>(constraints_.size()); }
  int first_slot(int constraint) const { return constraint < num_constraints() ? constraints_[constraint].first_slot : num_slots(); }
  /// Constraint j's kind and index into the problem's items (-1 for a limit), and its piece.
  const ConstraintSpec& constraint(int j) const { return pieces_[constraints_[j].piece].specs[constraints_[j].spec]; }
  int constraint_piece(int j) const { return constraints_[j].piece; }

  Trajectory trajectory(const Eigen::Ref<const Eigen::VectorXd>& z) const;
  /// z of the trajectory nearest a guess (solver.hpp, solve with an initial guess): the guess's
  /// position over each piece at degree n, less the Hermite polynomial of its own boundary values,
  /// which leaves what vanishes as the boundary conditions' homogeneous form does, tau^a (1 - tau)^b q
  /// for one q; a route's join states are the guess's there. Exact for a guess that is a
  /// polynomial of degree <= n on each piece meeting the boundary states, e.g. a lower-degree solution.
  Eigen::VectorXd from_trajectory(const Trajectory& guess) const;
  /// The cheapest path through points (tau of the whole, (x, y) [m]), softly: the optimum of cost
  /// + mu/2 sum |p(tau_i) - w_i|^2, so that more points than a low degree can meet give a
  /// least-squares compromise.
  Eigen::VectorXd through_points(const std::vector<Anchor>& points) const;
  /// z with a bump added that keeps every boundary condition: height [m] at its peak on each axis,
  /// bump_shape(tau) times it elsewhere (one polynomial only).
  Eigen::VectorXd bend(const Eigen::Ref<const Eigen::VectorXd>& z, const Eigen::Vector2d& height) const;
  /// The bump's shape, tau^a (1 - tau)^b scaled to 1 at its peak (16 tau^2 (1 - tau)^2 without
  /// boundary accelerations): 0 at both ends with the derivatives the boundary conditions fix.
  double bump_shape(double tau) const;
  /// argmin of the cost without constraints: one linear solve.
  Eigen::VectorXd unconstrained_optimum() const;

  double cost(const Eigen::Ref<const Eigen::VectorXd>& z) const;
  void cost_gradient(const Eigen::Ref<const Eigen::VectorXd>& z, Eigen::Ref<Eigen::VectorXd> gradient) const;
  const Eigen::MatrixXd& cost_hessian() const { return H_; }
  /// The size of the motion [m], translation invariant: the start-goal distance or |v| tf at an
  /// end, else the largest radius, else 1. The unit of z as Ipopt sees it.
  double length_scale() const { return length_scale_; }
  /// 1 / (length_scale^2 H_00): the cost in units in which the curvature of the first basis
  /// function (the slowest bend of the path) is one, so that Ipopt's absolute tolerances mean the
  /// same at every scale of space, time and weights, and at every degree.
  double cost_scale() const { return 1.0 / (length_scale_ * length_scale_ * std::max(H_(0, 0), H_(columns_, columns_))); }

  /// Computes every slot's value, gradient and curvature at z; false where a constraint
  /// polynomial's extrema cannot be computed (z too large for double precision). Skip::slack: a
  /// constraint proven met with room (slack_bound of its scale) gets no root finding and its
  /// interior slots are padding: by its polynomial's Chebyshev bound c_0 - sum_k |c_k|, or, for a
  /// static circle or a wall, by distance_bound.hpp's stays_farther. Exact: the bound is a true
  /// lower bound, so its violation is 0; but its slots carry no model, which suits an engine that
  /// judges steps by violation alone (the SQP), not one whose barrier follows the slots' values
  /// (Ipopt). Skip::met: every constraint proven met is padding, for lowest() of the violated ones.
  bool evaluate(const Eigen::Ref<const Eigen::VectorXd>& z, Skip skip = Skip::none);
  /// After evaluate(): constraint j's lowest slot in distance form and its tau (of the whole);
  /// value +infinity where none is active (no interior minimum: the minimum is at an end, which
  /// the boundary states fix, or the constraint was proven slack).
  Extremum lowest(int constraint) const;
  /// After evaluate(): the position p(tau) [m] and its derivative dp/dtau [m] of the point
  /// evaluated, at tau of the whole.
  Eigen::Vector2d position(double tau) const;
  Eigen::Vector2d position_tau(double tau) const;
  /// Slot values in distance form (>= 0 is feasible) from the last evaluate().
  const Eigen::VectorXd& slot_values() const { return values_; }
  /// Slot gradients, one row per slot, from the last evaluate().
  const Eigen::MatrixXd& slot_jacobian() const { return jacobian_; }
  /// Adds sum_s multiplier(s) * Hessian of slot s into hessian (full, symmetric).
  void add_slot_hessians(const double* multipliers, Eigen::Ref<Eigen::MatrixXd> hessian) const;

 private:
  struct Slot {
    int spec = 0;          // index into its piece's specs
    bool at_end = false;   // a fixed tau (0 or 1) instead of a moving local minimum
    double end_tau = 0.0;
    int piece = 0;
    // Filled by evaluate():
    double tau = 0.0;      // where the slot's value is taken, in its piece's tau
    int part = 0;          // the part of the spec that applies at the slot's tau
    bool active = false;   // false: padding, the value is a constant 1 with zero gradient
    bool crossing = false; // where the path crosses a wall's line between its ends (fill_crossing)
    double curvature = 0;  // g_tautau at the minimum, scaled; <= 0 drops the moving-minimum term
    double first = 0;      // dc/dg times scale, for the chain rule from g / scale to the slot c
    double second = 0;     // d2c/dg2 times scale^2
  };
  // What evaluate() needs of a constraint's part beyond ConstraintPart: the restriction of the
  // trajectory to the part's interval (empty: the whole one) and its centre's derivative.
  struct PartCache {
    Eigen::MatrixXd restrict;
    Eigen::VectorXd centre_x_sigma, centre_y_sigma;  // dc/dsigma
    int degree = 0;                                   // of its g, the minimizer it takes
    bool band = false;                                // a wall's line between its ends
  };
  // One polynomial of the route: its time, its conditions, its columns of z's axis blocks, its
  // series per column and derivative, its constraints, and evaluate()'s series of it.
  struct Piece {
    double t0 = 0.0, duration = 1.0;
    int order0 = 2, order1 = 2;         // a and b: the conditions at tau = 0 and tau = 1
    int col = 0, cols = 0;              // columns col..col + cols - 1 of each axis
    int free_col = 0, nf = 0;           // q's columns among them (relative to col) and how many
    Eigen::MatrixXd basis[4];           // (n + 1) x cols: d^k/dtau^k of the piece per column, zero-padded
    Eigen::VectorXd x_offset[4], y_offset[4];  // the fixed boundary values' Hermite part
    std::vector<ConstraintSpec> specs;  // indices into the problem's items
    std::vector<std::vector<PartCache>> parts;  // per spec, per part
    Eigen::MatrixXd bubble_fit;         // nf x (n + 1): q's least-squares columns of a series, for from_trajectory
    Eigen::VectorXd x[4], y[4];         // evaluate(): its series and derivatives at z
  };
  struct Constraint {
    int piece, spec, first_slot;
  };
  // A candidate minimum of a spec: g there, tau, the part, g_tautau.
  struct Candidate {
    double value, tau;
    int part;
    double curvature;
    bool operator<(const Candidate& other) const { return value < other.value; }
  };
  void add_piece(Piece piece, bool last);
  void finish();
  void fill_slot(int s, double tau, int part, double curvature);
  // A slot where the path crosses a wall's line between its ends. There the distance is 0 whatever
  // small change z makes, which gives Ipopt no direction; the slot measures instead how far the
  // crossing point must move along the wall to pass its nearer end, -(min(w, L - w) + c) / c, w
  // its distance from the first end, and its gradient moves the crossing (tau*(z) with the line's
  // signed distance h = 0 there). It meets the end circle's (d - c) / c = -1 as w reaches an end.
  void fill_crossing(int s, double tau, int part);
  // Whether a static circle or a wall stays at least sqrt(1 + room) times its radius from the
  // piece evaluated last, by a bound (exact) rather than its extrema.
  bool far_from_path(const Piece& piece, const ConstraintSpec& spec, double room) const;
  // The piece at tau of the whole and tau's value in it.
  const Piece& piece_at(double tau, double& local) const;
  // The part of a piece's spec that applies at the piece's tau (its first where none does).
  int part_at(const Piece& piece, const ConstraintSpec& spec, double tau) const;
  // Position at tau of the whole as offset + (basis' z_x, basis' z_y): basis holds every column's value there.
  void position_map(double tau, Eigen::Ref<Eigen::VectorXd> basis, Eigen::Vector2d& offset) const;
  IntervalMinimizer& minimizer(int degree);


  Problem problem_;
  int n_ = 0;
  int columns_ = 0;                     // variables per axis
  double tf_ = 1.0;
  std::vector<Piece> pieces_;
  std::vector<Constraint> constraints_;
  Eigen::MatrixXd H_;
  Eigen::VectorXd g_;
  double c_ = 0.0;
  double length_scale_ = 1.0;
  mutable Eigen::VectorXd hz_;          // H z, so that cost() does not allocate

  std::vector<Slot> slots_;
  int minima_per_constraint_ = 1;
  Eigen::VectorXd values_;
  Eigen::MatrixXd jacobian_;
  Eigen::MatrixXd u_;                   // per slot: d p^(k) / dz_axis at the slot's tau (its piece's columns)
  Eigen::MatrixXd grad_g_;              // per slot: d g / dz (2 columns_), scaled
  Eigen::MatrixXd w_;                   // per slot: d g_tau / dz (2 columns_), scaled
  // Work space for evaluate(): a part's restriction of the piece's series; g, g', g''; a minimizer
  // per degree of g; the candidates of one spec.
  Eigen::VectorXd x_part_, y_part_;
  Eigen::VectorXd poly_, poly_d1_, poly_d2_;
  std::vector<int> minimizer_degree_;
  std::vector<IntervalMinimizer> minimizers_;
  std::vector<Candidate> candidates_;
};

}  // namespace omnitraj::detail
