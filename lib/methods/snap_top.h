// Shared by the planner's two methods (ga, random): the ranked candidates' cost summary and the
// snap of the top ones into the proposal.
#pragma once

#include <vector>

#include "methods/method.h"

namespace graspsynth::internal {

/// Sets the proposal's best and median finite cost (inf when none is finite) and adds the first
/// `proposal->to_validate` finite-cost candidates, snapped (SPEC §3.7), closing from the scene's
/// preshape; times the snap.
void SnapTop(const Scene& scene, const SceneModels& models, const std::vector<Candidate>& ranked, Proposal* proposal);

}  // namespace graspsynth::internal
