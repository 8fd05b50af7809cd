// Export of a scene and its planned grasps (what `graspsynth export` writes): one binary glTF 2.0
// file (tinygltf) with the object, the clutter and the hand posed at each chosen grasp, and a
// self-contained viewer page that embeds it.
//
// The glTF's layout, which the viewer and the tests rely on (node names are unique):
//   world                        Z-up world turned to glTF's Y-up (-90° about x); extras: counts
//     object                     the object's true surface, named as in the scene (extras.role)
//     clutter / <obstacle>       every obstacle by its scene name (the support plane among them)
//     grasps / grasp-R           one per exported grasp; extras: rank, cost, F, S, X, valid,
//                                reason, detail, epsilon, contacts, preshape, approach frame
//       grasp-R/closed / grasp-R/<link>       the hand at the end of the controller
//       grasp-R/open / grasp-R/open/<link>    the hand where the controller started (refined pose)
//       grasp-R/contacts / grasp-R/contact-K  2 mm spheres at the contacts; grasp-R/normals: 1 cm
//                                             lines along their outward normals (LINES)
//     samples                    (with a SampleLayer) the object samples O_dp as POINTS with COLOR_0:
//       samples/concm            coloured by ConCM safety (paper Fig. 8): red where unsafe (ConCM < β),
//                                yellow to green from β to the cap
//       samples/cylcm            coloured by CylCM (Fig. 3): dark blue at 0 to yellow at the cap
// Link geometry is the collision geometry the validator uses (primitives tessellated, meshes as
// their convex hulls), in metres. Materials: object, clutter, hand, hand_open, contact.
#pragma once

#include <Eigen/Core>
#include <string>
#include <vector>

#include "io/grasp_file.h"
#include "scene/scene.h"

namespace graspsynth {

/// Which grasps of a file to export.
enum class GraspSelection {
  kValid,  ///< every grasp validation called valid (the default)
  kAll,    ///< every grasp with a candidate
  kRank,   ///< the grasps of the given ranks
};

/// Indices into file.grasps of the grasps to export, in rank order. Throws std::invalid_argument
/// with what is missing and what to try (no valid grasp, a rank the file does not have, a file
/// without grasps); `origin` names the file in messages.
std::vector<size_t> SelectGrasps(const GraspFile& file, GraspSelection selection, const std::vector<int>& ranks,
                                 const std::string& origin);

/// Throws std::invalid_argument when the grasp file was not planned in this scene with its hand:
/// the scene digest (or, for files without one, the object's mesh and pose) and the hand's name
/// and joints must agree.
void CheckGraspFileScene(const GraspFile& file, const Scene& scene, const std::string& origin);

/// The object samples and their clearance maps (paper Figs. 3 and 8), to export beside the grasps.
struct SampleLayer {
  std::vector<Eigen::Vector3d> points;  ///< O_dp, world frame
  std::vector<double> cone;             ///< ConCM per sample, m
  std::vector<double> cylinder;         ///< CylCM per sample, m
  std::vector<char> unsafe;             ///< 1 where ConCM < β
  double cone_cap{0};                   ///< m; ConCM's cap (l_max)
  double cylinder_cap{0};               ///< m; CylCM's cap (l_max + the cylinder's length)
  double beta{0};                       ///< m; the safety threshold β
};

/// What an export holds.
struct ExportCounts {
  int nodes{0};       ///< every node, groups included
  int meshes{0};
  int triangles{0};   ///< over every node that draws a triangle mesh (a shared mesh once per node)
  int grasps{0};
  int contacts{0};
  int samples{0};     ///< object samples (0 without a SampleLayer)
};

/// The binary glTF (.glb) of the scene and the chosen grasps (indices into file.grasps).
/// With `samples`, the object samples coloured by their maps too (a "samples" group).
std::string ExportGlb(const Scene& scene, const GraspFile& file, const std::vector<size_t>& chosen, ExportCounts* counts,
                      const SampleLayer* samples = nullptr);

/// The chosen grasps for a motion planner, as YAML (the convention is written at its top): in the
/// scene's robot_base frame (the world when it has none), each grasp's URDF root pose where the
/// fingers close, a pre-grasp pose `standoff` metres back along the approach, the joints at both,
/// and whether the straight approach from the pre-grasp pose with the open hand is clear of the
/// clutter (CheckStraightApproach, every millimetre).
std::string MotionPlannerYaml(const Scene& scene, const GraspFile& file, const std::vector<size_t>& chosen, double standoff,
                              int* clear_approaches = nullptr);

/// The viewer page: `page_template` with its placeholders replaced: @TITLE@ by the title,
/// @SCRIPTS@ by each script inlined in a <script> element, @MODEL@ by the .glb in base64, and
/// @COUNTS@ by the counts as JSON (what the page's self-test expects to find). One file that
/// opens offline from file://.
std::string ViewerPage(const std::string& page_template, const std::vector<std::string>& scripts, const std::string& glb,
                       const ExportCounts& counts, const std::string& title);

}  // namespace graspsynth
