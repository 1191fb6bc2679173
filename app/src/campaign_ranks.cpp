// CampaignRanks: one process (an atomic counter), or MPI ranks (a counter in an MPI window on rank 0,
// advanced by MPI_Fetch_and_op; MPI calls serialised by a mutex, MPI_THREAD_SERIALIZED).
#include "rubble/app/campaign_ranks.hpp"

#include "rubble/app/scene_error.hpp"

#include <atomic>
#include <cstdlib>
#include <mutex>
#include <stdexcept>
#include <vector>

#ifdef RUBBLE_HAVE_MPI
#include <mpi.h>
#endif

namespace rubble::app {

namespace {

/// Started by mpirun (OpenMPI, or a PMI launcher such as srun).
bool launchedByMpirun() {
    for (const char* v : {"OMPI_COMM_WORLD_SIZE", "PMIX_RANK", "PMI_RANK"})
        if (std::getenv(v)) return true;
    return false;
}

}  // namespace

struct CampaignRanks::Impl {
    bool mpi = false;
    int rank = 0, size = 1;
    std::size_t count = 0;
    std::atomic<std::size_t> local{0};
#ifdef RUBBLE_HAVE_MPI
    std::mutex mutex;
    MPI_Win window = MPI_WIN_NULL;
    long long* counter = nullptr;  ///< rank 0's, in the window
#endif
};

CampaignRanks::CampaignRanks() : impl_(std::make_unique<Impl>()) {
    if (!launchedByMpirun()) return;
#ifdef RUBBLE_HAVE_MPI
    int provided = 0;
    MPI_Init_thread(nullptr, nullptr, MPI_THREAD_SERIALIZED, &provided);
    if (provided < MPI_THREAD_SERIALIZED) {
        MPI_Finalize();
        throw std::runtime_error("campaign: the MPI library does not offer MPI_THREAD_SERIALIZED");
    }
    impl_->mpi = true;
    MPI_Comm_rank(MPI_COMM_WORLD, &impl_->rank);
    MPI_Comm_size(MPI_COMM_WORLD, &impl_->size);
    MPI_Win_allocate(impl_->rank == 0 ? sizeof(long long) : 0, sizeof(long long), MPI_INFO_NULL, MPI_COMM_WORLD,
                     &impl_->counter, &impl_->window);
#else
    throw std::runtime_error("campaign: started by mpirun, but this rubble was built without MPI (install libopenmpi-dev and rebuild)");
#endif
}

CampaignRanks::~CampaignRanks() {
#ifdef RUBBLE_HAVE_MPI
    if (impl_->mpi) {
        MPI_Win_free(&impl_->window);
        MPI_Finalize();
    }
#endif
}

int CampaignRanks::rank() const { return impl_->rank; }
int CampaignRanks::size() const { return impl_->size; }

void CampaignRanks::onFirstRank(const std::function<void()>& prepare) {
    std::string error;
    bool scene_error = false;
    if (impl_->rank == 0) {
        try {
            prepare();
        } catch (const SceneError& e) {
            error = e.what();
            scene_error = true;
        } catch (const std::exception& e) {
            error = e.what();
        }
    }
#ifdef RUBBLE_HAVE_MPI
    if (impl_->mpi) {
        int header[2] = {static_cast<int>(error.size()), scene_error ? 1 : 0};
        MPI_Bcast(header, 2, MPI_INT, 0, MPI_COMM_WORLD);
        error.resize(static_cast<std::size_t>(header[0]));
        MPI_Bcast(error.data(), header[0], MPI_CHAR, 0, MPI_COMM_WORLD);
        scene_error = header[1] != 0;
    }
#endif
    if (!error.empty()) {
        if (scene_error) throw SceneError(error);
        throw std::runtime_error(error);
    }
}

void CampaignRanks::barrier() {
#ifdef RUBBLE_HAVE_MPI
    if (impl_->mpi) MPI_Barrier(MPI_COMM_WORLD);
#endif
}

void CampaignRanks::begin(std::size_t count) {
    impl_->count = count;
    impl_->local = 0;
#ifdef RUBBLE_HAVE_MPI
    if (impl_->mpi) {
        if (impl_->rank == 0) {
            MPI_Win_lock(MPI_LOCK_EXCLUSIVE, 0, 0, impl_->window);
            *impl_->counter = 0;
            MPI_Win_unlock(0, impl_->window);
        }
        MPI_Barrier(MPI_COMM_WORLD);
    }
#endif
}

std::optional<std::size_t> CampaignRanks::next() {
    std::size_t k = 0;
#ifdef RUBBLE_HAVE_MPI
    if (impl_->mpi) {
        std::lock_guard lock(impl_->mutex);
        const long long one = 1;
        long long taken = 0;
        MPI_Win_lock(MPI_LOCK_SHARED, 0, 0, impl_->window);
        MPI_Fetch_and_op(&one, &taken, MPI_LONG_LONG, 0, 0, MPI_SUM, impl_->window);
        MPI_Win_unlock(0, impl_->window);
        k = static_cast<std::size_t>(taken);
    } else
#endif
        k = impl_->local++;
    if (k >= impl_->count) return std::nullopt;
    return k;
}

}  // namespace rubble::app
