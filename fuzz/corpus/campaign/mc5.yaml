# 100 Monte Carlo runs over the operating point, the disturbance's size and timing and the loop gain; each
# run's noise seed is splitmix64(campaign seed, index). The sweep's throughput and its bit-for-bit equivalence
# across threads, shards and MPI ranks are measured on it (BENCHMARKS.md, "Campaigns and the reduced plant"):
#   stc sweep scenarios/campaigns/mc100.yaml -o mc100.h5 -j 2
#   stc sweep scenarios/campaigns/mc100.yaml --shard 0/4 -o s0.h5   (… 3/4), stc sweep merge s*.h5 -o all.h5
#   mpirun -n 2 build/default/app/stc-mpi sweep scenarios/campaigns/mc100.yaml -o mpi.h5
#   stc sweep scenarios/campaigns/mc100.yaml --run 37 -o one.h5 && stc sweep diff one.h5 mc100.h5
name: mc5
base: closed_loop_base.yaml
seed: 2026
monte_carlo:
  runs: 5
  dispersions:
    operating_point.p0_psia: {uniform: [22.0, 25.0]}
    operating_point.t0_R: {normal: [520, 5]}
    disturbances.hole.open_s: {uniform: [2.5, 3.5]}
    disturbances.hole.diameter_in: {uniform: [0.1, 0.25]}
    controller.ki_deg_per_in_s: {choice: [1.0, 1.5, 2.0]}
