#pragma once
/// @file osim_reader.h
/// The .osim reader's internals, shared by osim_model.cpp (document, frames, bodies,
/// joints, constraints, markers, wrap objects) and osim_muscle.cpp (the ForceSet: muscles,
/// their parameters and geometry paths). Internal to lib/convert.

#include <map>
#include <memory>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include <tinyxml2.h>

#include "convert/osim_convert.h"
#include "convert/osim_xml.h"
#include "model/model.h"

namespace myospace::osim {

/// Re-expresses everything actuators hold on body `name` (bodies, points, directions, axes,
/// path points) on `parent`, whose frame has x_parent = R x_name + t (osim_actuator.cpp;
/// for the merge of welded bodies). False (nothing changed) if a moving path point on
/// `name` cannot be carried (R, t not the identity).
bool canMoveActuatorsToParent(const ModelData& d, const std::string& name, bool identity);
void moveActuatorsToParent(ModelData& d, const std::string& name, const std::string& parent,
                           const Eigen::Matrix3d& R, const Vec3& t);

/// A frame resolved to the body it is fixed on and its offset in that body.
struct ResolvedFrame {
  std::string body;  ///< "ground" for ground
  FrameOffset offset;
};

/// Re-expresses the point-on-line and constant-distance constraints and the force elements
/// on body `from` on body `to` (x_to = R x_from + t), when welded bodies are merged.
void moveLineDistanceAndForces(ModelData& d, const std::string& from, const std::string& to,
                               const Eigen::Matrix3d& R, const Vec3& t);

class OsimReader {
 public:
  OsimReader(const std::string& file, const ConvertOptions& options, ConversionReport* report);

  /// Parses and converts the whole file.
  ModelData read();

  // --- used by osim_muscle.cpp ---------------------------------------------------------
  Diagnostics& diagnostics() { return m_diag; }
  /// OpenSimDocument Version (e.g. 40000, 30000, 20302, 10905).
  int version() const { return m_version; }
  /// A frame named by a socket path (4.x), relative to the component at `owner` (an
  /// absolute component path), or by a body name (1.x-3.x). Fails on `node` when unknown.
  ResolvedFrame resolveFrame(const std::string& path, const std::string& owner, const OsimNode& node);
  /// The body a path point or marker is on and its location in that body frame (m).
  /// Reads socket_parent_frame (4.x) or body (1.x-3.x) and location.
  ResolvedFrame resolvePointFrame(const OsimNode& node, const std::string& owner);
  /// A coordinate named by a socket path (4.x) or by name (1.x-3.x); returns its name.
  std::string resolveCoordinate(const std::string& path, const std::string& owner, const OsimNode& node);
  ModelData& data() { return m_data; }
  /// A converted coordinate by name (null if none).
  const Coordinate* findCoordinate(const std::string& name) const;
  /// Each muscle's OpenSim default_activation (the class default where the file omits it).
  const std::map<std::string, double>& defaultActivations() const { return m_default_activations; }

 private:
  void readModel(const OsimNode& model);
  void checkUnits(const OsimNode& model);
  void registerFrames(const OsimNode& owner_node, const std::string& owner_path, const char* set_tag);
  void readBody(const OsimNode& body);
  void readWrapObjects(const OsimNode& owner, const std::string& body);
  void readJoint(const OsimNode& joint, const std::string& nested_child_body);
  void readCoordinates(const OsimNode& joint, Joint& j, const std::vector<OsimNode>& coordinates);
  void readSpatialTransform(const OsimNode& joint, const OsimNode& transform, Joint& j);
  void readScapulothoracic(const OsimNode& joint, const std::vector<OsimNode>& coordinates, Joint& j);
  void readConstraint(const OsimNode& constraint);
  void readMarker(const OsimNode& marker);
  void readForces(const OsimNode& model);  // osim_muscle.cpp
  void readMuscle(const OsimNode& muscle);  // osim_muscle.cpp
  void readPath(const OsimNode& muscle, const OsimNode& path, const std::string& owner, Muscle& m);  // osim_muscle.cpp
  // osim_actuator.cpp: CoordinateActuator, TorqueActuator, PointActuator, PathActuator,
  // PathSpring; the ForceSet's objects and the Model's <components> (Moco-era files)
  static bool isActuatorClass(const std::string& tag);
  void readActuator(const OsimNode& actuator);
  std::vector<OsimNode> forceObjects(const OsimNode& model) const;
  void readProbes(const OsimNode& model);  // osim_probes.cpp
  void unrepresentableObjects(const OsimNode& model, const char* set_tag, const char* what);
  // osim_forces.cpp: forces other than muscles, contact geometry, line/distance constraints
  static bool isPassiveForce(const std::string& tag);
  void readPassiveForce(const OsimNode& force, const OsimNode& model);
  ContactSurface readContactGeometry(const OsimNode& model, const std::string& name, const OsimNode& where);
  void checkContactGeometry(const OsimNode& model);
  bool readLineOrDistanceConstraint(const OsimNode& constraint);  // false: not one of these
  std::string socketBody(const OsimNode& node, const char* socket, const char* older, const std::string& owner);
  std::string normalisePath(const std::string& path, const std::string& owner) const;

  std::string m_file;
  Diagnostics m_diag;
  std::unique_ptr<tinyxml2::XMLDocument> m_document;
  const tinyxml2::XMLElement* m_defaults = nullptr;
  int m_version = 0;
  ModelData m_data;

  // component paths (4.x): bodies "/bodyset/B", "/ground"; offset frames by absolute path
  std::set<std::string> m_bodies;
  struct PendingFrame {
    const tinyxml2::XMLElement* element;
    std::string path;
  };
  std::map<std::string, PendingFrame> m_offset_frames;
  std::map<std::string, ResolvedFrame> m_resolved;
  int m_resolve_depth = 0;
  // coordinates: absolute path "/jointset/J/C" -> name; all names
  std::map<std::string, std::string> m_coordinate_paths;
  std::set<std::string> m_coordinate_names;
  std::map<std::string, double> m_default_activations;
  std::set<std::string> m_dropped_wraps;  // wrap objects left out (lenient)
  std::set<std::string> m_used_contact_geometry;  // ContactGeometrySet members a force uses
};

}  // namespace myospace::osim
