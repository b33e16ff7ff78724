#pragma once
/// @file simm_files.h
/// What SIMM joint (.jnt) and muscle (.msl) files say, in SIMM's own terms and units
/// (degrees for rotations and rotational gencoords, the file's length units), as read by
/// readSimmJointFile() / readSimmMuscleFile(). Grammar: ../shared/docs/simm-format.md.
/// simm_build.h turns this into a native ModelData.
///
/// Reading is strict about syntax (a malformed number, a missing keyword argument, an
/// unknown keyword inside a block, a truncated file are InputErrors naming file:line);
/// content that is valid SIMM but ignored for simulation (display settings, bones,
/// materials, views, IK-solver settings) is skipped and counted in `ignored`.

#include <array>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "common/error.h"
#include "common/math.h"
#include "convert/simm_preprocessor.h"

namespace myospace {

/// A numbered SIMM function table fN.
struct SimmFunction {
  enum class Type { NaturalCubic, Gcv, Linear, Step };
  int number = -1;
  Type type = Type::NaturalCubic;
  std::vector<double> x, y;  ///< SIMM units (see file comment)
  SourceLocation where;
};
const char* simmFunctionTypeName(SimmFunction::Type type);

/// A joint dof, or a path-point coordinate: a constant or fN(gencoord).
struct SimmDof {
  bool given = false;
  bool is_function = false;
  double constant = 0;   ///< length units, or degrees for r1..r3
  int function = -1;     ///< fN
  std::string gencoord;  ///< GC of fN(GC)
  SourceLocation where;
};

struct SimmMarker {
  std::string name;
  Vec3 location = Vec3::Zero();
  double weight = 1;
  bool fixed = false;
  SourceLocation where;
};

struct SimmSegment {
  std::string name;
  double mass = 0;
  bool mass_given = false;
  Vec3 mass_center = Vec3::Zero();
  Eigen::Matrix3d inertia = Eigen::Matrix3d::Zero();  ///< about the COM, segment axes
  std::vector<SimmMarker> markers;
  SourceLocation where;
};

struct SimmJoint {
  std::string name;
  std::string parent, child;  ///< "segments A B": from A to B
  /// `order`: four entries, 0 = t, 1..3 = r1..r3. Default t r1 r2 r3.
  std::array<int, 4> order{0, 1, 2, 3};
  SourceLocation order_where;
  std::array<Vec3, 3> axes{Vec3::UnitX(), Vec3::UnitY(), Vec3::UnitZ()};
  std::array<bool, 3> axis_given{false, false, false};
  std::array<SourceLocation, 3> axis_where;
  /// tx, ty, tz, r1, r2, r3
  std::array<SimmDof, 6> dofs;
  SourceLocation where;
};

struct SimmGencoord {
  std::string name;
  double range_min = 0, range_max = 0;  ///< sorted; degrees or length units
  bool range_given = false;
  double default_value = 0;
  bool clamped = true;
  bool locked = false;
  bool wrap = false;
  double tolerance = 0;
  double pd_stiffness = 0;
  std::vector<std::pair<std::string, SourceLocation>> restraints;  ///< "restraint fN" etc.
  SourceLocation where;
};

/// beginwrapobject in a joint file (read and named; not simulated).
struct SimmWrapObject {
  std::string name;
  std::string type = "sphere";       ///< sphere | cylinder | ellipsoid | torus
  std::string segment;               ///< empty: SIMM's segment 0 (the ground)
  std::vector<double> radius;        ///< as given (1, 2 or 3 numbers); empty: SIMM's default
  double height = 0.1;               ///< cylinder length
  Vec3 translation = Vec3::Zero();   ///< in the segment frame, length units
  Eigen::Matrix3d rotation = Eigen::Matrix3d::Identity();  ///< object axes in the segment frame
  std::string quadrant = "all";      ///< all, +x, -x, +y, -y, +z, -z
  std::string method = "hybrid";     ///< wrapmethod (ellipsoids)
  bool active = true;
  SourceLocation where;
};

/// An optional SIMM number with where it was given.
struct SimmValue {
  bool given = false;
  double value = 0;
  SourceLocation where;
};

/// A muscle curve: a reference to fN or an inline table (natural cubic).
struct SimmCurve {
  bool given = false;
  int function = -1;              ///< fN, or -1 for an inline table
  std::vector<double> x, y;       ///< inline table
  SourceLocation where;
};

struct SimmPathPoint {
  std::array<SimmDof, 3> coordinates;  ///< x, y, z: constants or fN(GC) (moving point)
  std::string segment;
  bool via = false;
  std::string range_gencoord;
  double range_min = 0, range_max = 0;  ///< sorted; degrees or length units
  SourceLocation where;
};

struct SimmWrapReference {
  std::string name;
  std::string method;            ///< hybrid|midpoint|axial or empty
  int range_start = -1, range_end = -1;
  SourceLocation where;
};

struct SimmMuscle {
  std::string name;
  SimmValue max_force, optimal_fiber_length, tendon_slack_length, pennation_angle,
      max_contraction_velocity, muscle_model;
  /// tendon force-length, active force-length, passive force-length, force-velocity
  std::array<SimmCurve, 4> curves;
  std::map<std::string, SimmValue> dynamic;  ///< declared dynamic parameters given
  std::vector<SimmPathPoint> points;
  std::vector<std::string> groups;
  std::vector<SimmWrapReference> wraps;
  bool has_excitation = false;
  SourceLocation where;
};
extern const char* const kSimmCurveNames[4];

struct SimmJointFile {
  std::string path;
  std::string name;
  std::string length_units, force_units;
  SourceLocation length_units_where;
  std::string gravity = "-Y";  ///< as written; default -Y
  SourceLocation gravity_where;
  std::string muscle_file;     ///< `muscle_file` keyword, as written
  std::vector<SimmSegment> segments;
  std::vector<SimmJoint> joints;
  std::vector<SimmGencoord> gencoords;
  std::map<int, SimmFunction> functions;
  std::vector<SimmWrapObject> wrap_objects;
  std::vector<std::pair<std::string, SourceLocation>> constraint_objects;
  std::vector<std::string> notes;  ///< redefined functions, skipped blocks
  std::map<std::string, int> ignored;  ///< keyword -> count, display/solver content skipped
  SimmPreprocessed preprocessed;
};

struct SimmMuscleFile {
  std::string path;
  std::vector<std::string> dynamic_parameters;
  std::optional<SimmMuscle> default_muscle;
  std::vector<SimmMuscle> muscles;
  std::map<int, SimmFunction> functions;
  std::vector<std::string> notes;
  std::map<std::string, int> ignored;
  SimmPreprocessed preprocessed;
};

/// Reads (preprocesses and parses) a joint file. `lenient`: unknown top-level keywords
/// are skipped with a warning (resynchronising at the next known keyword) instead of an
/// error.
/// @throws InputError naming file:line.
SimmJointFile readSimmJointFile(const std::string& path, bool lenient, std::vector<std::string>& warnings,
                                const SimmPreprocessorOptions& options = {});
/// Reads a muscle file.
SimmMuscleFile readSimmMuscleFile(const std::string& path, bool lenient, std::vector<std::string>& warnings,
                                  const SimmPreprocessorOptions& options = {});

}  // namespace myospace
