#pragma once
/// @file muscle_path.h
/// Musculotendon paths on the skeleton: the length l(q) of every muscle, its lengthening
/// speed l_dot = L(q) u, the muscle Jacobian L(q) = dl/dq (De Sapio et al. 2005, Eq 2)
/// computed analytically, and moment arms r = -dl/dq.
///
/// Paths. A path is the ordered list of its *active* points: fixed points always, via
/// (conditional) points while their coordinate lies in [range_min, range_max] (inclusive),
/// moving points always, with each location component that names a coordinate given by
/// its function of that coordinate (the others from `location`). Between the active
/// points P_0..P_{n-1} (ground frame) the path is
/// - Straight: the polyline, l = sum_k |P_{k+1} - P_k|;
/// - CatmullRom (paper Fig 11): the uniform Catmull-Rom spline through the active points.
///   Segment k (P_k to P_{k+1}) is C_k(t) = 0.5 [1 t t^2 t^3] M [Q_{k-1} Q_k Q_{k+1} Q_{k+2}],
///   t in [0, 1], with M the standard Catmull-Rom basis matrix (tension 1/2) and control
///   points Q_j = P_j, plus two reflected ghost points Q_{-1} = 2 P_0 - P_1 and
///   Q_n = 2 P_{n-1} - P_{n-2}. The end tangents are therefore the end chords, and a
///   two-point spline is the straight segment. Its length is the sum over segments of
///   integral_0^1 |C_k'(t)| dt by composite Gauss-Legendre quadrature with a fixed rule
///   (kCatmullRomPanels panels of kCatmullRomNodesPerPanel nodes). Measured per segment
///   against a converged reference: relative error below 1e-13 for turns of up to 115
///   degrees at the segment's ends with neighbouring chords 0.2 to 5 times its own,
///   below 1e-8 at 143 degrees, and growing towards a cusp (5e-6 at 160 degrees). The
///   derivative of the length is the exact derivative of that quadrature sum, so L is
///   consistent with l to rounding.
///
/// The muscle Jacobian. With g_j = dl/dP_j (straight: g_j = e_{j-1} - e_j, e_k the unit
/// vector from P_k to P_{k+1}, e_{-1} = e_{n-1} = 0; spline: chain rule through the
/// ghost points), row i of L is sum_j g_j^T J_j (J_j the 3 x nu station Jacobian of P_j)
/// plus, for moving points, g_j^T R_GB df/dq_c on the u column of the coordinate c that
/// drives a location component. Per state the object takes from the Skeleton only body
/// poses and, for the few "probe" bodies that are deepest in the tree among the bodies
/// the paths touch, one angular and one origin Jacobian; from those it forms, for each
/// generalized speed u_c, the spatial velocity (w_c, v_c) of the subtree that u_c moves
/// (v_c: velocity of the point of that subtree at the ground origin), so that
/// L_ic = sum_bodies w_c . (sum_j P_j x g_j) + v_c . (sum_j g_j). Columns of coordinates
/// that move every body of a path alike are exactly zero (a muscle is internal: its
/// forces have no net wrench) and are not computed.
///
/// Wrapping (wrap_geometry.h). A path with wraps is evaluated in three steps: (1) its
/// active points as above; (2) OpenSim 4.6's wrap loop over them: for each wrap of the
/// path, in order, every straight segment between the active points of its `range` (and
/// the tangent points of the path's other wraps) is wrapped over the surface by the pure
/// function of its kind; a segment that crosses the surface (MandatoryWrap) is taken at
/// once, otherwise the wrapped segment that lengthens the path least; the surface's two
/// tangent points are inserted into the path. With two or more wraps the loop repeats
/// until the length changes by less than kWrapLoopLengthTolerance (at most
/// kWrapLoopMaxIterations passes), and if on the first pass the first wrap did not wrap
/// while the second found a point inside its surface, the first two are swapped, as
/// OpenSim does. Deviation: OpenSim stops at 0.5 mm and 8 passes; where that matters (two
/// surfaces in contact at once) OpenSim's length is not exact anyway (stale tangent points,
/// docs/model-format.md), and the loose stop makes the length jump by up to 0.5 mm when
/// the number of passes changes, which costs the integrator rejected steps (Rajagopal2016,
/// 0.2 s at rtol 1e-6: 126 rejected steps with OpenSim's stop, 86 with ours). The length is the sum of the
/// straight segments plus each wrap's arc on its surface. (3) The muscle Jacobian by the
/// same virtual-power argument as straight paths: the tangent points are taken as points
/// fixed on the surface's body, so a wrap adds one more body to the wrench step, and the
/// arc (internal to that body) adds nothing. For surfaces on which the wrapped path is a
/// geodesic (cylinder, sphere) this is exactly dl/dq: by the envelope theorem moving the
/// tangent points along the surface does not change l to first order. For the
/// ellipsoid's and torus's approximate paths it is OpenSim's moment arm (its
/// MomentArmSolver applies the same point forces), which may differ from d l/dq by the
/// approximation's error. l_dot = L u by the same argument.
///
/// Signs: l in m, l_dot in m/s (> 0 lengthening), L in m/rad (rotational u) or m/m
/// (translational u); the moment arm about coordinate c is -L_ic (OpenSim's
/// computeMomentArm convention): positive when tension accelerates the coordinate
/// positively. A zero-length straight segment (coincident consecutive points, below
/// kCoincidentPointDistance) contributes no direction (its e is taken as 0).
///
/// Each wrap of each path keeps the last four segments it wrapped (end points in the
/// surface frame, compared bit for bit) with their results: the wrap functions are pure, so
/// a repeated segment gets exactly the result computed for it before (the wrap loop's later
/// passes repeat segments, and so do states that move none of the path's bodies, such as
/// finite-difference columns of other coordinates).
///
/// A MusclePaths is per-simulation workspace bound to one Skeleton: construction
/// allocates everything; updatePositions() and updateSpeeds() allocate nothing themselves
/// (Simbody allocates inside the Skeleton queries updatePositions() makes: realizing
/// Position and its Jacobian operators).
///
/// Reference: De Sapio V, Warren J, Khatib O, Delp S (2005) Simulating the task-level
/// control of human motion: a methodology and framework for implementation. The Visual
/// Computer 21(5):289-302. doi:10.1007/s00371-005-0284-4. Deviation: the paper does not
/// define its Catmull-Rom end conditions or quadrature; the choices above are ours.

#include <limits>
#include <string>
#include <vector>

#include "common/math.h"
#include "common/function.h"
#include "model/model.h"
#include "skeleton/skeleton.h"
#include "skeleton/wrap_geometry.h"

namespace myospace {

/// Composite Gauss-Legendre rule for Catmull-Rom segment lengths (see file comment).
constexpr int kCatmullRomPanels = 2;
constexpr int kCatmullRomNodesPerPanel = 16;
/// m: straight segments shorter than this have no direction (e = 0).
constexpr double kCoincidentPointDistance = 1e-12;

/// m: the convergence test of the loop over two or more wraps of one path (OpenSim: 5e-4).
constexpr double kWrapLoopLengthTolerance = 1e-6;
/// Passes of that loop at most (OpenSim: 8); it converges geometrically, in 4-10 passes on
/// the shared models.
constexpr int kWrapLoopMaxIterations = 40;

/// The wrap surface of a model wrap object, for wrap_geometry.h (method from the
/// path's PathWrap).
WrapSurface makeWrapSurface(const WrapObject& object, const PathWrap& wrap);

/// Length of the uniform Catmull-Rom spline through `points` (m, any common frame), as
/// defined in the file comment, and its gradient: `gradient[j]` = dl/dP_j (unitless).
/// @pre points.size() >= 2, gradient.size() == points.size(). Allocates nothing.
double calcCatmullRomLength(const std::vector<Vec3>& points, std::vector<Vec3>& gradient);
/// The same with an explicit point count (first `count` entries used).
double calcCatmullRomLength(const Vec3* points, int count, Vec3* gradient);
/// Length of the polyline through `points` and its gradient dl/dP_j (e_{j-1} - e_j).
double calcPolylineLength(const Vec3* points, int count, Vec3* gradient);
/// A point of the Catmull-Rom spline: segment k in [0, count-2], parameter t in [0, 1].
Vec3 calcCatmullRomPoint(const Vec3* points, int count, int segment, double t);

/// Lengths, speeds and the muscle Jacobian of every muscle of a Skeleton's model, at the
/// Skeleton's working state.
class MusclePaths {
 public:
  /// Precomputes the tree topology the paths use and allocates all workspace. Keeps a
  /// reference to `skeleton` (which must outlive this object). Muscles are in
  /// Model::muscles() order.
  explicit MusclePaths(const Skeleton& skeleton);
  /// The same for other paths of the skeleton's model (path actuators' and path springs'),
  /// in the given order; each must outlive this object and be valid for the model (as a
  /// validated model's actuator paths are).
  MusclePaths(const Skeleton& skeleton, std::vector<const MusclePath*> paths);

  const Skeleton& skeleton() const { return *m_skeleton; }
  int numMuscles() const { return static_cast<int>(m_muscles.size()); }
  int nu() const { return m_nu; }

  /// Recomputes l(q) and L(q) (and the active points) at the Skeleton's working q, then
  /// l_dot. Requires nothing but a set state. Allocates nothing itself.
  void updatePositions();
  /// updatePositions() for the listed muscles only (indices), at the Skeleton's working q;
  /// the others keep what the last update gave them, which is still exact where the state
  /// changed only in coordinates they do not cross (crosses(): their length and L row depend
  /// on those alone). For finite differences that move one coordinate at a time. Asks the
  /// Skeleton only for the poses of the listed muscles' bodies and the Jacobians of the
  /// probes that give their columns; their results are bitwise those of a full update.
  void updatePositions(const std::vector<int>& muscles);
  /// Recomputes l_dot = L u (Eq 2 divided by dt) from the working u; valid after
  /// updatePositions() at the same q (Skeleton::setSpeeds keeps q). Allocates nothing.
  void updateSpeeds();
  /// updatePositions() then updateSpeeds().
  void update() {
    updatePositions();
    updateSpeeds();
  }

  /// l, m, one per muscle.
  const VectorX& getLengths() const { return m_lengths; }
  /// l_dot, m/s, one per muscle (> 0 lengthening).
  const VectorX& getLengtheningSpeeds() const { return m_speeds; }
  /// L(q) = dl/dq, r x nu (u space; Eq 2). Row i is muscle i.
  const MatrixX& getMuscleJacobian() const { return m_jacobian; }
  /// Moment arm of muscle i about model coordinate c: -L(i, coordinateUIndex(c)),
  /// m (rotational) or dimensionless (translational).
  double getMomentArm(int muscle, int coordinate) const;

  /// Active points of muscle i at the last updatePositions() (m, in ground), origin first.
  int getNumActivePoints(int muscle) const;
  const Vec3& getActivePoint(int muscle, int k) const;
  /// Model path-point index (into Muscle::path.points) of active point k.
  int getActivePointIndex(int muscle, int k) const;

  /// The whole current path of muscle i (m, in ground): its active points with the
  /// tangent points of its wraps inserted, origin first (equals the active points for a
  /// path that does not wrap at this q). Node k is a tangent point of the path's wrap w
  /// (index into Muscle::path.wraps) when getPathNodeWrap(i, k) == w, else -1.
  int getNumPathNodes(int muscle) const;
  const Vec3& getPathNode(int muscle, int k) const;
  int getPathNodeWrap(int muscle, int k) const;
  /// The result of muscle i's wrap w at the last updatePositions(): status (of the
  /// segment it wrapped, or of the last segment it tried) and, when it wraps, tangent
  /// points in the surface frame and the arc length.
  const WrapGeometry& getWrapGeometry(int muscle, int w) const;
  /// Whether muscle i's path has wraps.
  bool hasWraps(int muscle) const;

  /// The bodies whose angular and origin Jacobians updatePositions() asks the Skeleton
  /// for (two queries each per state): the deepest path-carrying bodies whose joint
  /// chains hold every crossed coordinate. Its cost per state is these queries, one
  /// bodyPose() per path-carrying body, and O(points + crossed columns) per muscle.
  const std::vector<int>& getJacobianProbeBodies() const { return m_probe_bodies; }

  /// Whether muscle i's length can depend on model coordinate c: c's joint lies on the
  /// tree path between two bodies that carry points of the path (it moves some of those
  /// bodies relative to the others), or a via or moving point of the path refers to c.
  /// Coordinates that act only through constraints (a coupler's independent coordinate)
  /// are not counted. Fixed at construction; cheap.
  bool crosses(int muscle, int coordinate) const;
  /// Muscles (indices, ascending) that cross model coordinate c.
  std::vector<int> findMusclesCrossing(int coordinate) const;

 private:
  struct PointDef {
    int model_index = 0;
    int body = 0;       // model body index (0 = ground)
    int body_slot = 0;  // index into the muscle's body list
    PathPointKind kind = PathPointKind::Fixed;
    Vec3 location = Vec3::Zero();
    int via_coordinate = -1;  // model coordinate index
    double range_min = 0, range_max = 0;
    int moving_coordinate[3] = {-1, -1, -1};  // model coordinate index per axis
    int moving_u[3] = {-1, -1, -1};           // its u index
    Function moving_function[3];
  };
  struct WrapDef {
    WrapSurface surface;
    int body = 0;       // model body index carrying the surface
    int body_slot = 0;  // index into the muscle's body list
    Eigen::Matrix3d R_BS = Eigen::Matrix3d::Identity();  // surface frame in the body
    Vec3 p_BS = Vec3::Zero();
    int object = -1;                     // index into ModelData::wrap_objects
    int range_begin = 0, range_end = 0;  // model path-point indices, 0-based, inclusive
    bool active = true;
  };
  struct MuscleDef {
    PathInterpolation interpolation = PathInterpolation::Straight;
    std::vector<PointDef> points;
    std::vector<WrapDef> wraps;
    std::vector<int> bodies;                    // distinct bodies carrying points
    std::vector<std::vector<int>> body_columns; // per body: crossed u columns it moves with
    std::vector<int> columns;                   // all u columns L may be non-zero in
    std::vector<int> crossed_coordinates;       // model coordinates, ascending
    std::vector<int> probes;                    // indices into m_probe_bodies giving its columns
    int offset = 0;                             // into the flat per-point workspace
    int node_offset = 0;                        // into the flat per-node workspace
    int wrap_offset = 0;                        // into the flat per-wrap workspace
  };

  void buildTree();
  void buildMuscle(int i, std::vector<char>& body_used, std::vector<char>& column_needed);
  void buildProbes(const std::vector<char>& body_used, const std::vector<char>& column_needed);
  void allocateWorkspace(int num_points);
  bool isOnChain(int ancestor, int body) const;
  void updateSpatialColumns(size_t probe);
  void updateMuscle(int i);
  int collectActivePoints(int i);
  void updateStraightMuscle(int i, int n);
  void updateWrappedMuscle(int i, int n);
  int applyWraps(int i, int n);
  void removeWrapNodes(int i, int w, int& count);
  Vec3 surfacePoint(const WrapDef& wrap, const Vec3& p_G) const;
  Vec3 groundPoint(const WrapDef& wrap, const Vec3& p_S) const;
  double nodeLengthAndGradients(int i, int count);
  void accumulateJacobianRow(int i, const Vec3* nodes, const Vec3* gradients, const int* refs, int count);

  const Skeleton* m_skeleton;
  int m_nu = 0;
  std::vector<const MusclePath*> m_path_defs;  // one per path, in order
  std::vector<MuscleDef> m_muscles;
  // tree: parent body of each body (-1 for ground), the u columns and model coordinates
  // of each body's own joint
  std::vector<int> m_parent_body;
  std::vector<std::vector<int>> m_body_own_columns, m_body_own_coordinates;
  // bodies whose Jacobians give every needed column, with the columns each provides
  std::vector<int> m_probe_bodies;
  std::vector<std::vector<int>> m_probe_columns;
  std::vector<int> m_used_bodies;
  // updatePositions(muscles): per body and per probe, the update that last refreshed it
  std::vector<unsigned> m_body_stamp, m_probe_stamp;
  unsigned m_stamp = 0;

  // per-state workspace
  std::vector<BodyPose> m_poses;  // indexed by model body index
  MatrixX m_angular_columns;      // 3 x nu: w_c, rad/s per unit u_c, in ground
  MatrixX m_linear_columns;       // 3 x nu: v_c at the ground origin, in ground
  MatrixX m_jacobian_scratch_angular, m_jacobian_scratch_linear;
  std::vector<Vec3> m_points;          // active points, flat, per muscle at offset
  std::vector<Vec3> m_gradients;       // dl/dP of active points
  std::vector<int> m_active_defs;      // PointDef index of each active point
  std::vector<Vec3> m_moving_terms;    // per active point and axis: R_GB e_axis f'(q)
  std::vector<int> m_num_active;       // per muscle
  std::vector<Vec3> m_body_moments, m_body_forces;  // per muscle body slot (max size)
  // wrapped paths: nodes (ground), their gradients dl/dnode and references (k >= 0:
  // active point k; -1 - (2 w + side): tangent point side 0/1 of wrap w), per muscle at
  // node_offset; per wrap of a muscle at wrap_offset: geometry and wrap loop scratch
  std::vector<Vec3> m_nodes, m_node_gradients;
  std::vector<int> m_node_refs;
  std::vector<int> m_num_nodes;
  std::vector<WrapGeometry> m_wrap_geometry;
  std::vector<Vec3> m_tangent_points;  // per wrap: t1, t2 in ground
  std::vector<int> m_wrap_order;
  std::vector<WrapStatus> m_wrap_results;
  // per wrap of a muscle (at wrap_offset): the last kWrapCacheEntries segments it wrapped
  // (end points in the surface frame) and their results; calcWrap is a pure function, so
  // a segment equal bit for bit to a kept one has exactly the kept result (the wrap loop's
  // later passes, and states that move none of the path's bodies, repeat segments)
  static constexpr int kWrapCacheEntries = 4;
  struct WrapCacheEntry {
    Vec3 p1 = Vec3::Constant(std::numeric_limits<double>::quiet_NaN()), p2 = p1;  // NaN: empty
    WrapGeometry geometry;
  };
  std::vector<WrapCacheEntry> m_wrap_cache;
  std::vector<int> m_wrap_cache_next;  // per wrap: the entry to overwrite next
  const WrapGeometry& cachedWrap(int wrap_index, const WrapDef& wrap, const Vec3& p1, const Vec3& p2);
  VectorX m_lengths, m_speeds;
  MatrixX m_jacobian;
};

/// Lengths and moment arms of the muscles crossing one coordinate over a sweep of its
/// values (what `myospace inspect --moment-arms` prints).
struct MomentArmSweep {
  int coordinate = -1;             ///< model coordinate index
  std::vector<double> values;      ///< rad or m, the swept coordinate values
  std::vector<int> muscles;        ///< model muscle indices crossing the coordinate
  MatrixX lengths;                 ///< m, values.size() x muscles.size()
  MatrixX moment_arms;             ///< m (rotational) or 1 (translational), -dl/dq_c
};

/// Sweeps model coordinate `coordinate` over `values`, every other q as in `base_q`
/// (size nq), sets the Skeleton's working state to each (u = 0; constraints are not
/// projected) and records the lengths and moment arms of the muscles crossing it.
/// Restores the Skeleton's working state at the end. `paths` must be bound to `skeleton`.
/// @throws InputError if the coordinate is not scalar (ball, ellipsoid or free rotation).
MomentArmSweep calcMomentArmSweep(Skeleton& skeleton, MusclePaths& paths, int coordinate,
                                  const VectorX& base_q, const std::vector<double>& values);

}  // namespace myospace
