#pragma once
/// @file model.h
/// The musculoskeletal model description: bodies, joints with their coordinates,
/// constraints, stations, gravity and muscles with their paths. Plain, validated,
/// immutable data: no Simbody, no XML.
///
/// Conventions (see docs/model-format.md):
/// - SI units, radians. Vectors are expressed in the frame named by the field.
/// - A frame on a body is given by a position (m) and a body-fixed X-Y-Z Euler rotation
///   (rad), as OpenSim's location/orientation: R = Rx(o.x) Ry(o.y) Rz(o.z).
/// - The body named "ground" is implicit and fixed (mass 0).
/// - Joint kinds (the joint frames F on the parent and M on the child):
///     weld 0 coordinates; pin 1 (rotation about F's z); slider 1 (translation along F's x);
///     universal 2 (rotation about x, then the new y); ball 3 (quaternion q, angular
///     velocity u; see docs); planar 3 (rotation about z, translation along x, y);
///     free 6 (ball + translation x, y, z); custom 1-6 (six spatial axes);
///     scapulothoracic 4 (OpenSim ScapulothoracicJoint: M slides on an ellipsoid fixed in
///     F and wings about an axis in its tangent plane; see ScapulothoracicParameters).

#include <array>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "common/error.h"
#include "common/math.h"
#include "model/force_elements.h"
#include "model/frame_offset.h"
#include "common/function.h"
#include "muscle/metabolics.h"
#include "muscle/muscle_parameters.h"

namespace myospace {

/// A rigid body. Inertia is about the centre of mass, in the body frame.
struct Body {
  std::string name;
  /// kg, >= 0. 0: a massless body (inertia 0), allowed where the assembled mass matrix
  /// stays positive definite (the Skeleton checks; docs/model-format.md).
  double mass = 0;
  Vec3 mass_center = Vec3::Zero(); ///< m, in the body frame.
  /// kg m^2 about the COM: (Ixx, Iyy, Izz) and products (Ixy, Ixz, Iyz).
  Vec3 inertia_moments = Vec3::Zero();
  Vec3 inertia_products = Vec3::Zero();
  /// true: the inertia need not be physical (principal moments >= 0 satisfying the
  /// triangle inequality, as any mass distribution has), only pass Simbody's own test
  /// (isSimbodyValidInertia), and is used as given, as OpenSim 4.6 uses an .osim body's
  /// inertia (docs/model-format.md).
  bool allow_nonphysical_inertia = false;
  SourceLocation source;
};

/// Whether a central inertia (moments Ixx, Iyy, Izz; products Ixy, Ixz, Iyz, kg m^2) passes
/// Simbody's own test (SimTK::Inertia::isValidInertiaMatrix, enforced by Debian's build):
/// moments >= 0 satisfying the triangle inequality and |2 Iyz| <= Ixx, |2 Ixz| <= Iyy,
/// |2 Ixy| <= Izz, in the body frame, to Simbody's slop. Weaker than physical (which asks
/// it of the principal moments): what a body with allow_nonphysical_inertia must meet.
bool isSimbodyValidInertia(const Vec3& moments, const Vec3& products);

enum class MotionType { Rotational, Translational, Coupled };

/// A generalized coordinate of a joint.
struct Coordinate {
  std::string name;
  MotionType motion = MotionType::Rotational;
  double default_value = 0;  ///< rad or m.
  double default_speed = 0;  ///< rad/s or m/s.
  double range_min = -kPi;   ///< rad or m.
  double range_max = kPi;    ///< rad or m.
  bool clamped = false;      ///< keep the value inside [range_min, range_max].
  bool locked = false;       ///< hold at default_value (speed zero).
  SourceLocation source;
};

enum class JointKind { Weld, Pin, Slider, Universal, Ball, Planar, Free, Custom, Scapulothoracic, Ellipsoid };
const char* jointKindName(JointKind kind);
/// Number of coordinates a joint kind has (custom: -1, depends on its axes).
int jointKindCoordinateCount(JointKind kind);
/// Whether coordinate `index` of a joint of this kind is one of three rotations that
/// Simbody holds as one quaternion (ball and ellipsoid: 0..2; free: 0..2), so that it has
/// no scalar q of its own: its value is that body-fixed X-Y-Z angle of the quaternion and
/// its speed a component of the angular velocity of M in F, expressed in F.
bool isQuaternionCoordinate(JointKind kind, int index);

/// One axis of a custom joint's spatial transform: a rotation about or translation along
/// `axis` (unit vector in the parent joint frame F; rotation axes of later rotations turn
/// with the earlier ones, as in OpenSim's SpatialTransform). The amount is
/// `function(coordinate)` or the constant `function(0)` when `coordinate` is empty.
struct SpatialAxis {
  Vec3 axis = Vec3::UnitX();
  std::string coordinate;  ///< empty: constant
  Function function = Function::linear(1.0, 0.0);
};

/// A scapulothoracic joint's geometry (OpenSim ScapulothoracicJoint). Its four rotational
/// coordinates, in order: abduction a, elevation e, upward rotation r, winging w.
/// With D = diag(ellipsoid_radii) and R_S = Ry(a) Rx(-e) Rz(r) (body-fixed; S is the
/// frame that slides on the ellipsoid): S's origin is at D (R_S z) in F (on the ellipsoid
/// centred at F's origin, semi-axes along F's x, y, z), and M is S turned by w about the
/// winging axis: the unit axis (-sin d, cos d, 0) in S through the point (o_x, o_y, 0) of S
/// (d = winging_axis_direction, o = winging_axis_origin). So at zero coordinates M is F
/// shifted by (0, 0, r_z). Each coordinate's speed is its value's time derivative.
struct ScapulothoracicParameters {
  Vec3 ellipsoid_radii = Vec3::Ones();            ///< m, semi-axes along F's x, y, z, > 0.
  std::array<double, 2> winging_axis_origin{0, 0}; ///< m, (x, y) in S's tangent plane.
  double winging_axis_direction = 0;              ///< rad, about S's z, from S's y axis.
  SourceLocation source;  ///< where these were given (the joint's when not separate)
};

struct Joint {
  std::string name;
  JointKind kind = JointKind::Pin;
  std::string parent_body;
  std::string child_body;
  FrameOffset frame_in_parent;  ///< F, fixed on the parent.
  FrameOffset frame_in_child;   ///< M, fixed on the child.
  std::vector<Coordinate> coordinates;
  /// Custom joints only: rotation1..3 then translation1..3.
  std::array<SpatialAxis, 6> spatial;
  /// Scapulothoracic joints only.
  ScapulothoracicParameters scapulothoracic;
  /// Ellipsoid joints only: m, semi-axes D = diag(r) of the ellipsoid fixed in F (centred
  /// at F's origin, along F's x, y, z), each > 0. M's origin is at p_FM = D n with n = R_FM z
  /// (M's z axis in F), a point on the surface (Simbody MobilizedBody::Ellipsoid; OpenSim
  /// EllipsoidJoint radii_x_y_z).
  Vec3 ellipsoid_radii = Vec3::Zero();
  SourceLocation source;
};

/// coordinate `dependent` = function(coordinate `independent`).
struct CoordinateCouplerConstraint {
  std::string name;
  std::string dependent;
  std::string independent;
  Function function = Function::linear(1.0, 0.0);
  SourceLocation source;
};

/// Frame1 on body1 coincides with frame2 on body2.
struct WeldConstraint {
  std::string name;
  std::string body1, body2;
  FrameOffset frame1, frame2;
  SourceLocation source;
};

/// Point1 on body1 coincides with point2 on body2 (ball-in-socket closure).
struct PointConstraint {
  std::string name;
  std::string body1, body2;
  Vec3 point1 = Vec3::Zero(), point2 = Vec3::Zero();  ///< m, in each body frame.
  SourceLocation source;
};

/// A point fixed on the follower body stays on a line fixed on the line body (Simbody
/// Constraint::PointOnLine, OpenSim PointOnLineConstraint; two equations). The name is
/// optional (OpenSim's constraints may be unnamed).
struct PointOnLineConstraint {
  std::string name;
  std::string line_body, follower_body;
  Vec3 line_direction = Vec3::UnitX();  ///< in the line body's frame, nonzero (normalised)
  Vec3 point_on_line = Vec3::Zero();    ///< m, in the line body's frame
  Vec3 point_on_follower = Vec3::Zero();  ///< m, in the follower body's frame
  SourceLocation source;
};

/// Two points, one on each body, stay `distance` apart (Simbody Constraint::Rod, OpenSim
/// ConstantDistanceConstraint; one equation). The name is optional.
struct ConstantDistanceConstraint {
  std::string name;
  std::string body1, body2;
  Vec3 point1 = Vec3::Zero(), point2 = Vec3::Zero();  ///< m, in each body frame
  double distance = 0;  ///< m, > 0
  SourceLocation source;
};

/// A named point on a body, for tasks and outputs.
struct Station {
  std::string name;
  std::string body;
  Vec3 location = Vec3::Zero();  ///< m, in the body frame.
  SourceLocation source;
};

enum class PathPointKind {
  Fixed,   ///< always on the path, fixed in its body
  Via,     ///< on the path while `coordinate` is in [range_min, range_max] (conditional)
  Moving,  ///< location components are functions of coordinates
};

struct PathPoint {
  std::string name;
  std::string body;
  PathPointKind kind = PathPointKind::Fixed;
  Vec3 location = Vec3::Zero();  ///< m, body frame (Moving: used for axes without a function).
  // via points
  std::string coordinate;
  double range_min = 0, range_max = 0;  ///< rad or m, inclusive.
  // moving points: per axis, a coordinate name (empty: use `location`) and function.
  std::array<std::string, 3> moving_coordinate;
  std::array<Function, 3> moving_function;
  SourceLocation source;
};

enum class PathInterpolation {
  Straight,    ///< straight segments between consecutive active points
  CatmullRom,  ///< centripetal-free uniform Catmull-Rom spline through the points (paper Fig 11)
};

/// A muscle path's use of a wrap object (OpenSim PathWrap): the path wraps over
/// `wrap_object` between path points range_begin..range_end (1-based, inclusive, OpenSim's
/// `range`; -1 -1 = the whole path). Evaluated by skeleton/muscle_path.h.
struct PathWrap {
  std::string wrap_object;
  std::string method = "hybrid";  ///< OpenSim wrapping method: hybrid, midpoint, axial.
  int range_begin = -1, range_end = -1;
  SourceLocation source;
};

struct MusclePath {
  PathInterpolation interpolation = PathInterpolation::Straight;
  std::vector<PathPoint> points;  ///< origin first, insertion last; >= 2 fixed ends.
  std::vector<PathWrap> wraps;    ///< wrap objects the path wraps over, in order.
};

struct Muscle {
  std::string name;
  MuscleParameters parameters;
  MusclePath path;
  /// false: the muscle is kept (its states evolve, its outputs are written) but applies
  /// no force (OpenSim appliesForce = false, isDisabled = true in older files).
  bool applies_force = true;
  SourceLocation source;
};

struct Actuator;  // model/actuator.h (included at the end of this file)

enum class WrapKind { Cylinder, Sphere, Ellipsoid, Torus };

/// A wrapping surface fixed on a body (OpenSim WrapCylinder, WrapSphere, WrapEllipsoid,
/// WrapTorus), in the frame `frame` on the body (OpenSim translation and
/// xyz_body_rotation). `dimensions`, m: cylinder (radius, length, 0); sphere (radius, 0, 0);
/// ellipsoid (three semi-axes along the frame's x, y, z); torus (inner radius, outer
/// radius, 0). `quadrant`: OpenSim's quadrant word ("all", "+x", "-x", "+y", "-y", "+z",
/// "-z"): the side of the surface the path may wrap on.
struct WrapObject {
  std::string name;
  std::string body;
  WrapKind kind = WrapKind::Cylinder;
  Vec3 dimensions = Vec3::Zero();
  FrameOffset frame;
  std::string quadrant = "all";
  bool active = true;
  SourceLocation source;
};

/// Everything a model file says, mutable: what readers fill and ModelBuilder validates.
struct ModelData {
  std::string name;
  Vec3 gravity = Vec3(0, -9.80665, 0);  ///< m/s^2, in ground.
  std::vector<Body> bodies;             ///< not including ground
  std::vector<Joint> joints;
  std::vector<CoordinateCouplerConstraint> couplers;
  std::vector<WeldConstraint> welds;
  std::vector<PointConstraint> points;
  std::vector<Station> stations;
  std::vector<Muscle> muscles;
  SourceLocation source;  ///< the file (line of the root element)
  std::vector<WrapObject> wrap_objects;  ///< referenced by MusclePath::wraps by name
  std::vector<PointOnLineConstraint> points_on_line;
  std::vector<ConstantDistanceConstraint> constant_distances;
  ForceElements forces;  ///< passive force elements other than muscles (force_elements.h)
  std::vector<Actuator> actuators;       ///< non-muscle actuators, path springs (model/actuator.h)
  std::vector<MetabolicsProbe> probes;    ///< metabolic probes over the muscles (outputs only)
};

/// Where a coordinate lives: joint index and index within that joint.
struct CoordinateRef {
  int joint = -1;
  int index = -1;
};

/// A validated, immutable model. Copying is cheap (shared data).
class Model {
 public:
  /// Validates `data` (names unique and resolved, tree topology, ranges, finite and
  /// in-range parameters) and builds the lookup tables.
  /// @throws InputError naming file:line, element and bad value.
  explicit Model(ModelData data);

  const ModelData& data() const { return *m_data; }
  const std::string& name() const { return m_data->name; }
  const std::vector<Body>& bodies() const { return m_data->bodies; }
  const std::vector<Joint>& joints() const { return m_data->joints; }
  const std::vector<Muscle>& muscles() const { return m_data->muscles; }
  const std::vector<Station>& stations() const { return m_data->stations; }
  const std::vector<Actuator>& actuators() const { return m_data->actuators; }
  const std::vector<MetabolicsProbe>& probes() const { return m_data->probes; }

  /// All coordinates in model order (joint by joint, then within the joint).
  const std::vector<std::string>& coordinateNames() const { return m_coordinate_names; }
  int numCoordinates() const { return static_cast<int>(m_coordinate_names.size()); }
  const Coordinate& coordinate(int index) const;
  /// -1 when absent.
  int findCoordinateIndex(const std::string& name) const;
  int findBodyIndex(const std::string& name) const;  ///< 0 = ground, i+1 = bodies()[i]
  int findJointIndex(const std::string& name) const;
  int findMuscleIndex(const std::string& name) const;
  int findStationIndex(const std::string& name) const;
  int findActuatorIndex(const std::string& name) const;  ///< -1 when absent
  /// Joint that moves `body` (its child), -1 for ground.
  int findJointOfBody(const std::string& body) const;
  /// Joints ordered parent before child (Simbody's build order).
  const std::vector<int>& jointTopologicalOrder() const { return m_joint_order; }

 private:
  std::shared_ptr<const ModelData> m_data;
  std::vector<std::string> m_coordinate_names;
  std::vector<CoordinateRef> m_coordinate_refs;
  std::map<std::string, int> m_coordinate_index, m_body_index, m_joint_index, m_muscle_index,
      m_station_index, m_joint_of_body, m_actuator_index;
  std::vector<int> m_joint_order;
};

}  // namespace myospace

#include "model/actuator.h"
