#pragma once
/// @file force_elements.h
/// Passive force elements of a model other than muscles (docs/model-format.md, `<forces>`):
/// coordinate limit forces, coordinate springs, point-to-point springs, bushings and
/// Hunt-Crossley contact. Plain data in SI units and radians, validated by the Model
/// (validateForceElements()), applied by the Skeleton's Simbody system
/// (lib/skeleton/passive_forces.cpp) in every forward dynamics evaluation.
///
/// Each element follows the OpenSim 4 class it is imported from, with OpenSim's defaults
/// (converted to SI where OpenSim uses degrees):
/// - CoordinateLimit: OpenSim CoordinateLimitForce. With K_up(q) the quintic step
///   (SimTK::Function::Step, 10x^3 - 15x^4 + 6x^5) from 0 at q = upper_limit to
///   upper_stiffness at q = upper_limit + transition, and K_lo(q) the step from
///   lower_stiffness at q = lower_limit - transition to 0 at q = lower_limit,
///     f = -K_up(q) (q - upper_limit) + K_lo(q) (lower_limit - q)
///         - damping (K_up(q) / upper_stiffness + K_lo(q) / lower_stiffness) q_dot,
///   a generalized force on the coordinate (zero inside [lower_limit, upper_limit]).
/// - CoordinateSpring: OpenSim SpringGeneralizedForce, f = -stiffness (q - rest_value)
///   - viscosity q_dot on the coordinate.
/// - PointSpring: OpenSim PointToPointSpring (Simbody Force::TwoPointLinearSpring): the
///   tension stiffness (d - rest_length) along the line between the two points (d their
///   distance), pulling them together when positive.
/// - Bushing: OpenSim 4 BushingForce (Simbody Force::LinearBushing): frame2's deflection
///   from frame1 as body-fixed X-Y-Z angles q and the position p of frame2's origin in
///   frame1; generalized forces -(k .* q + c .* q_dot) on those six coordinates.
/// - Contact: OpenSim HuntCrossleyForce (Simbody HuntCrossleyForce on a contact set of
///   GeneralContactSubsystem): every pair of the element's surfaces, spheres and half
///   spaces, in contact generates Hunt-Crossley normal force and Stribeck friction with
///   the surfaces' combined materials.
/// - CoordinateExpression: OpenSim ExpressionBasedCoordinateForce, f = expression(q, qdot)
///   a generalized force on the coordinate (q in rad or m, qdot in rad/s or m/s).
/// - PointExpression: OpenSim ExpressionBasedPointToPointForce: with d the distance from
///   point1 to point2 and ddot its rate, the force F = expression(d, ddot) (N) along the
///   line between the points, pulling them together when positive (on body1 F (p2 - p1) / d,
///   on body2 the opposite; OpenSim 4.6 measured: validation/reference/generate_osim_forces.py).
/// - SmoothContact: OpenSim SmoothSphereHalfSpaceForce (Simbody SmoothSphereHalfSpaceForce,
///   Serrancoli et al. 2019): one sphere against one half space, a Hunt-Crossley normal force
///   and friction smoothed with tanh transitions.

#include <string>
#include <vector>

#include "common/error.h"
#include "common/math.h"
#include "model/frame_offset.h"

namespace myospace {

struct ModelData;

/// OpenSim CoordinateLimitForce, in SI units (OpenSim's rotational properties are per
/// degree and in degrees; the importer converts).
struct CoordinateLimitForce {
  std::string name;
  std::string coordinate;
  double upper_limit = 0;        ///< rad or m
  double lower_limit = 0;        ///< rad or m
  double upper_stiffness = 1;    ///< N m/rad or N/m, > 0 (OpenSim: 1 per degree)
  double lower_stiffness = 1;    ///< N m/rad or N/m, > 0
  double damping = 0.001;        ///< N m s/rad or N s/m, >= 0
  double transition = 0.1;       ///< rad or m, > 0
  SourceLocation source;
};

/// OpenSim SpringGeneralizedForce.
struct CoordinateSpring {
  std::string name;
  std::string coordinate;
  double stiffness = 0;   ///< N m/rad or N/m
  double rest_value = 0;  ///< rad or m (OpenSim rest_length)
  double viscosity = 0;   ///< N m s/rad or N s/m
  SourceLocation source;
};

/// OpenSim PointToPointSpring.
struct PointSpring {
  std::string name;
  std::string body1, body2;
  Vec3 point1 = Vec3::Zero(), point2 = Vec3::Zero();  ///< m, each in its body frame
  double stiffness = 1;    ///< N/m
  double rest_length = 0;  ///< m, >= 0
  SourceLocation source;
};

/// OpenSim 4 BushingForce.
struct Bushing {
  std::string name;
  std::string body1, body2;
  FrameOffset frame1, frame2;
  Vec3 rotational_stiffness = Vec3::Zero();     ///< N m/rad per X-Y-Z angle, >= 0
  Vec3 translational_stiffness = Vec3::Zero();  ///< N/m per axis of frame1, >= 0
  Vec3 rotational_damping = Vec3::Zero();       ///< N m s/rad, >= 0
  Vec3 translational_damping = Vec3::Zero();    ///< N s/m, >= 0
  SourceLocation source;
};

enum class ContactShape { Sphere, HalfSpace };

/// One surface of a contact element: its geometry on a body and its material
/// (OpenSim ContactSphere / ContactHalfSpace with a HuntCrossleyForce::ContactParameters).
/// A half space fills x > 0 of its frame: its surface is the frame's y-z plane and its
/// outward normal is the frame's -x axis (Simbody ContactGeometry::HalfSpace).
struct ContactSurface {
  std::string name;
  ContactShape shape = ContactShape::Sphere;
  std::string body;
  FrameOffset frame;         ///< the geometry's frame on the body (sphere: its centre)
  double radius = 0;        ///< m, spheres only, > 0
  double stiffness = 0;     ///< N/m^(3/2) (Hunt-Crossley), >= 0
  double dissipation = 0;   ///< s/m, >= 0
  double static_friction = 0;   ///< >= 0
  double dynamic_friction = 0;  ///< >= 0, <= static_friction
  double viscous_friction = 0;  ///< s/m, >= 0
  SourceLocation source;
};

/// OpenSim HuntCrossleyForce: one contact set; surfaces of it touch each other.
struct ContactForce {
  std::string name;
  double transition_velocity = 0.01;  ///< m/s, > 0 (Stribeck friction transition)
  std::vector<ContactSurface> surfaces;
  SourceLocation source;
};

/// OpenSim ExpressionBasedCoordinateForce: generalized force expression(q, qdot).
struct CoordinateExpression {
  std::string name;
  std::string coordinate;
  std::string expression;  ///< model/expression.h syntax over the variables q and qdot
  SourceLocation source;
};

/// OpenSim ExpressionBasedPointToPointForce: tension expression(d, ddot) between two points.
struct PointExpression {
  std::string name;
  std::string body1, body2;
  Vec3 point1 = Vec3::Zero(), point2 = Vec3::Zero();  ///< m, each in its body frame
  std::string expression;  ///< over the variables d (m) and ddot (m/s); N, > 0 pulls together
  SourceLocation source;
};

/// The sphere or the half space of a SmoothContact. A sphere is centred at its frame's
/// origin (the frame's orientation has no effect); a half space fills x > 0 of its frame.
struct SmoothContactSurface {
  std::string name;
  std::string body;
  FrameOffset frame;
  double radius = 0;  ///< m, the sphere only, > 0
  SourceLocation source;
};

/// OpenSim SmoothSphereHalfSpaceForce, OpenSim's defaults. With x the penetration (m), v its
/// rate, k = 0.5 stiffness^(2/3) and the smoothings bd, bv:
///   Hertz         fh = (4/3) k sqrt(R k) (sqrt(x^2 + cf))^(3/2) (1/2 + tanh(bd x) / 2)
///   Hunt-Crossley fn = fh (1 + (3/2) dissipation v) (1/2 + tanh(bv (v + 2 / (3 dissipation))) / 2)
/// and the Stribeck friction of the slip speed (Simbody's SmoothSphereHalfSpaceForce).
struct SmoothContact {
  std::string name;
  SmoothContactSurface sphere, half_space;
  double stiffness = 1;                 ///< N/m^2 (plane strain modulus), >= 0
  double dissipation = 0;               ///< s/m, >= 0
  double static_friction = 0;           ///< >= 0
  double dynamic_friction = 0;          ///< >= 0
  double viscous_friction = 0;          ///< s/m, >= 0
  double transition_velocity = 0.01;    ///< m/s, > 0
  double constant_contact_force = 1e-5; ///< cf, m^2 inside the square root, >= 0
  double hertz_smoothing = 300;         ///< bd, 1/m, > 0
  double hunt_crossley_smoothing = 50;  ///< bv, s/m, > 0
  SourceLocation source;
};

/// All passive force elements of a model (ModelData::forces).
struct ForceElements {
  std::vector<CoordinateLimitForce> coordinate_limits;
  std::vector<CoordinateSpring> coordinate_springs;
  std::vector<PointSpring> point_springs;
  std::vector<Bushing> bushings;
  std::vector<ContactForce> contacts;
  std::vector<CoordinateExpression> coordinate_expressions;
  std::vector<PointExpression> point_expressions;
  std::vector<SmoothContact> smooth_contacts;

  bool empty() const {
    return coordinate_limits.empty() && coordinate_springs.empty() && point_springs.empty() &&
           bushings.empty() && contacts.empty() && coordinate_expressions.empty() &&
           point_expressions.empty() && smooth_contacts.empty();
  }
};

/// Checks every force element of `data` (names unique among the force elements when
/// given; coordinates exist and are scalar; bodies exist; parameters finite and in range).
/// @throws InputError naming file:line, the element and the bad value.
void validateForceElements(const ModelData& data);

/// Re-expresses the force elements on body `from` on body `to`, where `from`'s frame is
/// (R, t) in `to`'s (x_to = R x_from + t): for converters that merge welded bodies.
void moveForceElementsToBody(ForceElements& forces, const std::string& from, const std::string& to,
                             const Eigen::Matrix3d& R, const Vec3& t);

}  // namespace myospace
