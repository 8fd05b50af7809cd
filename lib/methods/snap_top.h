// Shared by the planner's methods (ga, random, two_handed): the ranked candidates' cost summary
// and the snap of the top ones into the proposal; the GA from given seeds.
#pragma once

#include <chrono>
#include <vector>

#include "methods/method.h"

namespace graspsynth::internal {

/// Sets the proposal's best and median finite cost (inf when none is finite) and adds the first
/// `proposal->to_validate` finite-cost candidates, snapped (SPEC §3.7), closing from the scene's
/// preshape; times the snap. With `separation` > 0 they are chosen best first among those at
/// least that far (PoseDistance) from every one already chosen, then filled up by rank.
void SnapTop(const Scene& scene, const SceneModels& models, const std::vector<Candidate>& ranked, double separation,
             Proposal* proposal);

/// The GA's proposal from `seeds` (ga and two_handed differ in their seeds only): the GA on the
/// scene's cost with `search_rng`, its top share (or options.validate) snapped and to be refined;
/// the search time counts from `start` (so that it includes drawing the seeds).
Proposal GaProposal(const Scene& scene, const SceneModels& models, const RunOptions& options,
                    const std::vector<Hpo>& seeds, Rng& search_rng, std::chrono::steady_clock::time_point start);

/// max(|Δp|, 0.1 m × the angle between the orientations): a position-like distance of two poses.
double PoseDistance(const Hpo& a, const Hpo& b);

/// The indices of `ranked`'s first `count` finite-cost candidates, chosen as SnapTop does.
std::vector<size_t> SelectDistinct(const std::vector<Candidate>& ranked, int count, double separation);

}  // namespace graspsynth::internal
