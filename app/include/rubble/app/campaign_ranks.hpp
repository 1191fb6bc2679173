// The processes of a campaign: one, or the ranks of `mpirun -np R rubble campaign ...` (OpenMPI,
// when rubble was built with it). Rank 0 prepares the directory and writes campaign.h5 and the
// report; every rank's jobs take the next pending sample from one counter held by rank 0
// (MPI_Fetch_and_op), so a rank asks for work whenever one of its jobs is free.
#pragma once

#include <cstddef>
#include <functional>
#include <memory>
#include <optional>
#include <string>

namespace rubble::app {

class CampaignRanks {
public:
    /// Joins MPI when this process was started by mpirun (and rubble has MPI); a single process
    /// otherwise. Throws std::runtime_error when started by mpirun without MPI support built in.
    CampaignRanks();
    ~CampaignRanks();
    CampaignRanks(const CampaignRanks&) = delete;
    CampaignRanks& operator=(const CampaignRanks&) = delete;

    int rank() const;
    int size() const;
    /// Runs `prepare` on rank 0 and hands its outcome to every rank: each returns, or each throws
    /// SceneError with rank 0's message (so a refusal is refused by every rank, before any run).
    void onFirstRank(const std::function<void()>& prepare);
    /// Every rank waits here for the others.
    void barrier();
    /// The next of `count` pending samples, each handed out once over every rank and job; none when
    /// all are taken. Call begin(count) on every rank first. Thread-safe.
    void begin(std::size_t count);
    std::optional<std::size_t> next();

private:
    struct Impl;
    std::unique_ptr<Impl> impl_;
};

}  // namespace rubble::app
