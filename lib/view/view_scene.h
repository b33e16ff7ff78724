#pragma once
/// @file view_scene.h
/// What the viewer (docs/viewer.md) draws of a model, and where, at each instant:
///  - the scene (static): per body simple shapes in its own frame (a capsule from its
///    joint centre to each child joint centre, a sphere at the joint centre; a body with
///    no child gets a capsule to twice its centre of mass, or a sphere when the centre of
///    mass sits at the joint), its wrap surfaces, the muscles' and stations' names, the
///    tasks (name, kind, axes, station) a page may drag;
///  - a frame (per instant): each body's pose in ground, each muscle's path (its active
///    points with the wrap tangent points and the arc between them on the surface) and
///    activation, the stations, the task targets and the external forces.
/// Both are compact JSON (positions rounded to 1e-4 m, rotations to 1e-4, activations to
/// 1e-3) for lib/view/view_page.h. Poses and paths are recomputed from q by the model's
/// own Skeleton and MusclePaths (lib/skeleton), so what is drawn is what was simulated.
///
/// Wrap arcs: the tangent points are the path evaluation's; the arc between them is
/// drawn as the cylinder's helix and the sphere's great circle (both exact geodesics),
/// the ellipsoid's as the great circle of the unit sphere mapped by its radii (close, not
/// exact), the torus's as the straight chord.

#include <memory>
#include <string>
#include <vector>

#include "common/math.h"
#include "model/model.h"
#include "model/scenario.h"

namespace myospace {

/// One instant to draw.
struct ViewInstant {
  double time = 0;                 ///< s
  VectorX q;                       ///< Skeleton generalized positions (size nq)
  std::vector<double> activation;  ///< per muscle (empty: drawn as 0)
  /// Task targets in ground (m), one per scene task; NaN components: not drawn.
  std::vector<Vec3> targets;
  struct Force {
    int body = 0;                  ///< model body index (0 = ground)
    Vec3 point = Vec3::Zero();     ///< m, in the body
    Vec3 force = Vec3::Zero();     ///< N, in ground
    std::string name;
  };
  std::vector<Force> forces;
};

/// A task as the page sees it: a target it can draw (and, live, drag).
struct ViewTask {
  std::string name;
  std::string kind;             ///< the task kind's word (control/task_kinds.h), e.g. "station"
  /// Ground axes (0 x, 1 y, 2 z) of a task whose coordinates are named x, y, z (station,
  /// centre of mass, ...): its target is a point the page draws; empty for other tasks.
  std::vector<int> axes;
  /// The point a station task moves (its station, or its body and point): the target's
  /// axes the task does not control are drawn at it. body -1: none.
  int body = -1;
  Vec3 point = Vec3::Zero();
};

class ViewScene {
 public:
  /// Builds the model's skeleton and muscle paths. `tasks` from a scenario's controller
  /// (empty without one). @throws InputError as Skeleton does.
  ViewScene(const Model& model, const std::vector<TaskSpec>& tasks = {});
  ~ViewScene();
  ViewScene(const ViewScene&) = delete;
  ViewScene& operator=(const ViewScene&) = delete;

  const Model& model() const;
  int nq() const;
  const std::vector<ViewTask>& tasks() const;

  /// q from model coordinate values (Model::coordinateNames() order; rad or m): scalar
  /// coordinates go to their q, the X-Y-Z body-fixed angles of a ball, ellipsoid or free
  /// rotation to its quaternion. Unconstrained (no projection).
  VectorX positionsFromCoordinates(const std::vector<double>& values) const;

  /// The static scene as a JSON object.
  std::string sceneJson() const;
  /// One instant as a JSON object (sets the skeleton's working state to q).
  std::string frameJson(const ViewInstant& instant);
  /// The ground position at q of a point fixed on a body (for the target axes a task does
  /// not control).
  Vec3 pointPosition(const VectorX& q, int body, const Vec3& point);

 private:
  struct Impl;
  std::unique_ptr<Impl> m_impl;
};

/// Appends `value` rounded to `decimals` decimals, as JSON ("null" when not finite).
void appendJsonNumber(std::string& out, double value, int decimals);
/// Appends a JSON string literal (quotes, escapes).
void appendJsonString(std::string& out, const std::string& value);

}  // namespace myospace
