#pragma once
// Slurm's tasks against the run's ranks. srun starts a job step of N tasks and says so to
// each of them (SLURM_STEP_NUM_TASKS, SLURM_PROCID); if those N processes do not form one MPI
// job of N ranks (this build runs one rank; or srun without --mpi=pmix made singletons),
// each would run the whole test into the same folder. A run (demcrete run, bench, the Python
// module's run_test) asks first and stops with the line this returns. Outside srun, or with
// the counts equal, it returns "".
#include <string>

namespace demcrete {

// `ranks`: the MPI ranks this process belongs to (1 in a build without MPI)
std::string slurmTaskMismatch(int ranks);

}  // namespace demcrete
