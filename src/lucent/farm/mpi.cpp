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
#include "lucent/core/shared_library.h"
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

// MPI's functions and the handles Lucent passes, from libmpi opened (RTLD_GLOBAL, for
// OpenMPI's plugins) when a render runs under mpirun: the program does not link MPI, which
// took 2 ms of every start. OpenMPI's handles are the addresses of its predefined objects;
// other MPIs' are constants.
#define LUCENT_MPI_FUNCTIONS(X) \
    X(MPI_Comm_rank) \
    X(MPI_Comm_size) \
    X(MPI_Finalize) \
    X(MPI_Get_count) \
    X(MPI_Init) \
    X(MPI_Initialized) \
    X(MPI_Iprobe) \
    X(MPI_Probe) \
    X(MPI_Recv) \
    X(MPI_Send)

struct MpiApi {
    LUCENT_MPI_FUNCTIONS(LUCENT_LIBRARY_FUNCTION)
    MPI_Comm world{};
    MPI_Datatype byte{}, integer{};
};

const MpiApi& mpi() {
    auto bind = [](MpiApi& api, void* library, const char* soname) {
        LUCENT_MPI_FUNCTIONS(LUCENT_BIND_LIBRARY_FUNCTION)
#if defined(OPEN_MPI)
        api.world = static_cast<MPI_Comm>(shared_library_symbol(library, soname,
                                                                "ompi_mpi_comm_world"));
        api.byte = static_cast<MPI_Datatype>(shared_library_symbol(library, soname,
                                                                   "ompi_mpi_byte"));
        api.integer = static_cast<MPI_Datatype>(shared_library_symbol(library, soname,
                                                                      "ompi_mpi_int"));
#else
        api.world = MPI_COMM_WORLD;
        api.byte = MPI_BYTE;
        api.integer = MPI_INT;
#endif
    };
    return library_functions<MpiApi>(LUCENT_MPI_SONAME, LUCENT_MPI_PACKAGE, +bind, true);
}

constexpr int kTagRequest = 1, kTagTiles = 2, kTagReport = 3, kTagStats = 4, kTagFilm = 5;

// Large buffers go in pieces: MPI counts are ints.
void send_bytes(const void* data, size_t size, int to) {
    const MpiApi& m = mpi();
    const char* p = static_cast<const char*>(data);
    for (size_t at = 0; at < size;) {
        int n = int(std::min<size_t>(size - at, size_t(1) << 30));
        m.MPI_Send(p + at, n, m.byte, to, kTagFilm, m.world);
        at += size_t(n);
    }
}

void receive_bytes(void* data, size_t size, int from) {
    const MpiApi& m = mpi();
    char* p = static_cast<char*>(data);
    for (size_t at = 0; at < size;) {
        int n = int(std::min<size_t>(size - at, size_t(1) << 30));
        m.MPI_Recv(p + at, n, m.byte, from, kTagFilm, m.world, MPI_STATUS_IGNORE);
        at += size_t(n);
    }
}

// MPI lives as long as the process: an animation renders frame after frame over it, and MPI
// may be initialised only once.
void start_mpi() {
    const MpiApi& m = mpi();
    int started = 0;
    m.MPI_Initialized(&started);
    if (started) return;
    m.MPI_Init(nullptr, nullptr);
    std::atexit([] { mpi().MPI_Finalize(); });
}

}  // namespace

MpiRender render_with_mpi(const Scene& scene, RenderState& state, const RenderOptions& options,
                          RayStats* stats) {
    start_mpi();
    const MpiApi& m = mpi();
    int rank = 0, size = 1;
    m.MPI_Comm_rank(m.world, &rank);
    m.MPI_Comm_size(m.world, &size);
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
            m.MPI_Iprobe(MPI_ANY_SOURCE, kTagRequest, m.world, &arrived, &status);
            if (!arrived) {
                std::this_thread::sleep_for(std::chrono::microseconds(500));
                continue;
            }
            m.MPI_Recv(&wanted, 1, m.integer, status.MPI_SOURCE, kTagRequest, m.world, &status);
            std::vector<int> given;
            for (int i = 0; i < wanted && next < tiles; ++i) given.push_back(next++);
            if (given.empty()) --working;
            m.MPI_Send(given.data(), int(given.size()), m.integer, status.MPI_SOURCE, kTagTiles,
                       m.world);
        }
        // The films, in rank order (any order would give the same sums).
        run.ranks.resize(size);
        SampleFilm part(width, height);
        for (int r = 1; r < size; ++r) {
            for (int arrived = 0; !arrived;) {
                m.MPI_Iprobe(r, kTagReport, m.world, &arrived, MPI_STATUS_IGNORE);
                if (!arrived) std::this_thread::sleep_for(std::chrono::microseconds(500));
            }
            m.MPI_Recv(&run.ranks[r], sizeof(RankReport), m.byte, r, kTagReport, m.world,
                       MPI_STATUS_IGNORE);
            RayStats s;
            m.MPI_Recv(&s, sizeof s, m.byte, r, kTagStats, m.world, MPI_STATUS_IGNORE);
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
            m.MPI_Send(&wanted, 1, m.integer, 0, kTagRequest, m.world);
            MPI_Status status;
            m.MPI_Probe(0, kTagTiles, m.world, &status);
            int count = 0;
            m.MPI_Get_count(&status, m.integer, &count);
            std::vector<int> given(size_t(std::max(count, 0)));
            m.MPI_Recv(given.data(), count, m.integer, 0, kTagTiles, m.world, MPI_STATUS_IGNORE);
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
        m.MPI_Send(&report, sizeof report, m.byte, 0, kTagReport, m.world);
        m.MPI_Send(&rays, sizeof rays, m.byte, 0, kTagStats, m.world);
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
