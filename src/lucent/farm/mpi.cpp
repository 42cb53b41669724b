// SPDX-License-Identifier: MIT
// A dynamic tile queue on rank 0 (requests of a few tiles, answered until none are left), then
// each worker's film and counters sent to rank 0 in rank order. The sums are exact, so the order
// in which tiles were rendered or films arrive does not show in the image.
#include "lucent/farm/mpi.h"

#include <algorithm>
#include <chrono>
#include <cstdlib>
#include <thread>

#include <fmt/format.h>

#if defined(LUCENT_WITH_MPI)
#include <mpi.h>
#endif

#include "lucent/core/error.h"
#include "lucent/scene/scene.h"

namespace lucent {

bool launched_by_mpirun() {
    for (const char* name : {"OMPI_COMM_WORLD_SIZE", "PMI_SIZE", "PMIX_SIZE"})
        if (const char* v = std::getenv(name)) return std::atoi(v) > 1;
    return false;
}

int mpirun_rank() {
    for (const char* name : {"OMPI_COMM_WORLD_RANK", "PMI_RANK", "PMIX_RANK"})
        if (const char* v = std::getenv(name)) return std::atoi(v);
    return 0;
}

std::string mpi_report(const MpiRender& run) {
    std::string out;
    double most = 0, least = 1e300;
    for (size_t r = 1; r < run.ranks.size(); ++r) {
        const RankReport& k = run.ranks[r];
        out += fmt::format("  rank {:<4} {} tiles, {:.3f} s, {} samples\n", r, k.tiles, k.seconds,
                           k.samples);
        most = std::max(most, k.seconds);
        least = std::min(least, k.seconds);
    }
    if (run.ranks.size() > 1)
        out += fmt::format("  balance  {:.2f} (the shortest rank's time over the longest's; rank 0 "
                           "hands out tiles)\n", most > 0 ? least / most : 1.0);
    return out;
}

#if defined(LUCENT_WITH_MPI)

namespace {

constexpr int kTagRequest = 1, kTagTiles = 2, kTagReport = 3, kTagStats = 4, kTagFilm = 5;

// Large buffers go in pieces: MPI counts are ints.
void send_bytes(const void* data, size_t size, int to) {
    const char* p = static_cast<const char*>(data);
    for (size_t at = 0; at < size;) {
        int n = int(std::min<size_t>(size - at, size_t(1) << 30));
        MPI_Send(p + at, n, MPI_BYTE, to, kTagFilm, MPI_COMM_WORLD);
        at += size_t(n);
    }
}

void receive_bytes(void* data, size_t size, int from) {
    char* p = static_cast<char*>(data);
    for (size_t at = 0; at < size;) {
        int n = int(std::min<size_t>(size - at, size_t(1) << 30));
        MPI_Recv(p + at, n, MPI_BYTE, from, kTagFilm, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
        at += size_t(n);
    }
}

// MPI lives as long as the process: an animation renders frame after frame over it, and MPI
// may be initialised only once.
void start_mpi() {
    int started = 0;
    MPI_Initialized(&started);
    if (started) return;
    MPI_Init(nullptr, nullptr);
    std::atexit([] { MPI_Finalize(); });
}

}  // namespace

MpiRender render_with_mpi(const Scene& scene, RenderState& state, const RenderOptions& options,
                          RayStats* stats) {
    start_mpi();
    int rank = 0, size = 1;
    MPI_Comm_rank(MPI_COMM_WORLD, &rank);
    MPI_Comm_size(MPI_COMM_WORLD, &size);
    MpiRender run;
    run.root = rank == 0;
    const int width = state.film.width(), height = state.film.height();
    const int tiles = ((width + kTileSize - 1) / kTileSize) * ((height + kTileSize - 1) / kTileSize);
    const size_t film_bytes = state.film.pixels().size() * sizeof(PixelSum);

    if (size == 1) {
        DistributionIntegrator().render_passes(scene, state, options, stats);
        return run;
    }
    if (rank == 0) {
        // The queue: each request names how many tiles the rank wants (its thread count).
        int next = 0, working = size - 1;
        while (working > 0) {
            int wanted = 0, arrived = 0;
            MPI_Status status;
            // Wait without spinning: OpenMPI's blocking receive polls and would take a core from
            // the ranks that render on the same machine.
            MPI_Iprobe(MPI_ANY_SOURCE, kTagRequest, MPI_COMM_WORLD, &arrived, &status);
            if (!arrived) {
                std::this_thread::sleep_for(std::chrono::microseconds(500));
                continue;
            }
            MPI_Recv(&wanted, 1, MPI_INT, status.MPI_SOURCE, kTagRequest, MPI_COMM_WORLD, &status);
            std::vector<int> given;
            for (int i = 0; i < wanted && next < tiles; ++i) given.push_back(next++);
            if (given.empty()) --working;
            MPI_Send(given.data(), int(given.size()), MPI_INT, status.MPI_SOURCE, kTagTiles,
                     MPI_COMM_WORLD);
        }
        // The films, in rank order (any order would give the same sums).
        run.ranks.resize(size);
        SampleFilm part(width, height);
        for (int r = 1; r < size; ++r) {
            for (int arrived = 0; !arrived;) {
                MPI_Iprobe(r, kTagReport, MPI_COMM_WORLD, &arrived, MPI_STATUS_IGNORE);
                if (!arrived) std::this_thread::sleep_for(std::chrono::microseconds(500));
            }
            MPI_Recv(&run.ranks[r], sizeof(RankReport), MPI_BYTE, r, kTagReport, MPI_COMM_WORLD,
                     MPI_STATUS_IGNORE);
            RayStats s;
            MPI_Recv(&s, sizeof s, MPI_BYTE, r, kTagStats, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
            if (stats) stats->add(s);
            receive_bytes(const_cast<PixelSum*>(part.pixels().data()), film_bytes, r);
            state.film.merge(part);
        }
        for (PixelProgress& p : state.pixels) p.done = 1;
    } else {
        auto start = std::chrono::steady_clock::now();
        RankReport report;
        RayStats rays;
        RenderOptions own = options;
        const int wanted = std::max(1, options.threads);
        // Every pixel starts done; a tile given to this rank wakes its pixels.
        for (PixelProgress& p : state.pixels) p.done = 1;
        const int tiles_x = (width + kTileSize - 1) / kTileSize;
        for (;;) {
            MPI_Send(&wanted, 1, MPI_INT, 0, kTagRequest, MPI_COMM_WORLD);
            MPI_Status status;
            MPI_Probe(0, kTagTiles, MPI_COMM_WORLD, &status);
            int count = 0;
            MPI_Get_count(&status, MPI_INT, &count);
            std::vector<int> given(size_t(std::max(count, 0)));
            MPI_Recv(given.data(), count, MPI_INT, 0, kTagTiles, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
            if (given.empty()) break;
            for (int tile : given) {
                int x0 = (tile % tiles_x) * kTileSize, y0 = (tile / tiles_x) * kTileSize;
                for (int y = y0; y < std::min(y0 + kTileSize, height); ++y)
                    for (int x = x0; x < std::min(x0 + kTileSize, width); ++x)
                        state.pixels[size_t(y) * width + x] = PixelProgress();
            }
            own.tiles = given;
            DistributionIntegrator().render_passes(scene, state, own, &rays);
            report.tiles += int(given.size());
        }
        report.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
        report.samples = state.samples();
        MPI_Send(&report, sizeof report, MPI_BYTE, 0, kTagReport, MPI_COMM_WORLD);
        MPI_Send(&rays, sizeof rays, MPI_BYTE, 0, kTagStats, MPI_COMM_WORLD);
        send_bytes(state.film.pixels().data(), film_bytes, 0);
        if (stats) stats->add(rays);
    }
    return run;
}

#else

MpiRender render_with_mpi(const Scene&, RenderState&, const RenderOptions&, RayStats*) {
    throw Error("this lucent was built without MPI: install libopenmpi-dev and rebuild "
                "(scripts/install-deps.sh does), or run the parts of docs/farm.md");
}

#endif

}  // namespace lucent
