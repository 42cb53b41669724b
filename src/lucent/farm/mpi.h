// SPDX-License-Identifier: MIT
// `mpirun -n N lucent render ...`: rank 0 hands out tiles as ranks ask for them, every rank
// renders into its own film, and rank 0 adds the films' exact sums: the one-process image.
#pragma once

#include <string>
#include <vector>

#include "lucent/render/distribution.h"

namespace lucent {

/// True when this process was started by mpirun (OpenMPI's or a PMI launcher's environment)
/// in a world of more than one process.
bool launched_by_mpirun();

/// This process's rank as mpirun's environment gives it (0 when not under mpirun).
int mpirun_rank();

/// What one rank did.
struct RankReport {
    int tiles = 0;
    double seconds = 0;
    uint64_t samples = 0;
};

struct MpiRender {
    bool root = false;               ///< This is rank 0, which writes the image.
    std::vector<RankReport> ranks;   ///< On rank 0: every worker's, by rank (rank 0 hands out).
};

/// Renders the scene over the MPI world into `state` (complete on rank 0); `options.threads`
/// threads on each rank. Initialises MPI on the first call; it is finalised at exit. Throws Error when built without MPI.
MpiRender render_with_mpi(const Scene& scene, RenderState& state, const RenderOptions& options,
                          RayStats* stats);

/// The report's lines for the ranks: tiles, time and samples of each, and the load balance.
std::string mpi_report(const MpiRender& run);

}  // namespace lucent
