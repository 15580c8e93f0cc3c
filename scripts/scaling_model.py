#!/usr/bin/env python3
"""Strong and weak scaling of one case over MPI ranks, and the full-size study's wall time on
clusters of 64-core nodes, from this machine's measurements (docs/benchmarks.md, "Ranks").

Measured (inputs): the 1-rank rate on the peers' 100k bed (the paper's 50 d x 50 d x 39 d layer),
and `mpirun -np P quicksand bench` BENCH lines at P = 2, 4, 8 (oversubscribed: counts, not
times): point-to-point messages and bytes per rank and substep, collectives per substep.
Model of a substep on P ranks (Bx x By bricks, one thread each):
  t(P) = tau N/P (1 + kappa g(P)) / (1 + kappa g(1))        the force loop and the rest, per rank
       + m(P) alpha + b(P) / beta                            ghost exchange and force return
       + c alpha 2 log2 P                                    reductions (each a reduce + broadcast)
       + t_solve / s + (2 alpha log2 P + 2 F / beta) / s     replicated fluid solve, summed deposit
       + (N R / beta) / k                                    the gather on rank 0 for probes/outputs
with beta the bandwidth of a brick's faces (on its node, or a share of the node's link for the
faces a node's 8 x 8 block of bricks has on its edge), g(P) the ghosts per local particle (b(P) / 168 bytes per ghost: 21 doubles a substep),
b(P) and m(P) scaled from the measured counts by the cut faces' length per brick, s DEM substeps
per fluid step, F the deposit's bytes (9 fields x 3757 cells), R the bytes per particle of a
gather, k the substeps between samples. Network: alpha and beta per rank (assumed: a 64-core node
on 100-200 Gb/s InfiniBand shares it among its cores).
Usage: scripts/scaling_model.py RATE_1RANK BENCH_DIR   (BENCH_DIR/comm_np{2,4,8}.txt)
The last two tables are the study submitted to SLURM (`quicksand study --launcher slurm`) with
every case a job of 4 nodes x 64 ranks, and of one node x 64 ranks: its stages one after the other (a stage is submitted when the
ones above it are complete), each stage's cases over the jobs in the queue at once, longest
first; the time the jobs wait for nodes is the cluster's and is not in it.
"""
import math
import re
import sys

N = 104563            # the full-size layer after trimming (docs/studies.md)
LX = LY = 0.05        # m, 50 d
KAPPA = 0.3           # cost of a ghost against a local particle in the force loop (binned and scanned, no pair of its own)
ALPHA = 3e-6          # s per message (assumed, inter-node MPI latency; shared memory is faster)
BETA_NODE = 5e9       # bytes/s per rank to a neighbour on its node (assumed: shared-memory copies)
BETA_NET = 0.35e9     # bytes/s per rank off its node (assumed: 200 Gb/s InfiniBand shared by 64 cores)
CORES_PER_NODE = 64
T_SOLVE = 8e-3        # s per fluid step, Darcy on 17 x 17 x 13 cells (docs/benchmarks.md)
SUBSTEPS = 500        # DEM substeps per fluid step at the paper's adaptive 1e-3 s fluid step (dt 1.9 us)
DEPOSIT_BYTES = 9 * 3757 * 8
GATHER_BYTES = 8 * 45  # a particle's record plus its share of pairs, per gather
SAMPLE_EVERY = 500    # substeps between probe samples (1 ms)
# Full-size simulated seconds per case: calibration (docs/studies.md) and pressurization
# 0.02 s + 50 x (the reduced study's onset - 0.02 s) + 0.05 s of slip (docs/results.md's onsets).
CALIBRATION_S = [1.25, 0.89, 0.73, 0.63]
ONSETS = [0.2350, 0.1350, 0.1450, 0.0870, 0.0490, 0.0370, 0.4420, 0.3240, 0.2660, 0.1960, 0.0775, 0.0580,
          0.6285, 0.5170, 0.3770, 0.2965, 0.1030, 0.0820]
PRESSURIZATION_S = [0.02 + 50 * (t - 0.02) + 0.05 for t in ONSETS]
H_PER_S = {"packing": 1.71, "calibration": 2.67, "pressurization": 2.49}  # hours per simulated second on one core
PACKING_S = 0.08      # the packing case's simulated seconds (108 000 spheres, docs/studies.md)


def bricks(p):
    best = None
    for bx in range(1, p + 1):
        if p % bx == 0:
            by = p // bx
            cut = (2 * LY / by if bx > 1 else 0) + (2 * LX / bx if by > 1 else 0)
            if best is None or cut < best[0] - 1e-15 or (abs(cut - best[0]) < 1e-15 and max(bx, by) < max(best[1])):
                best = (cut, (bx, by))
    return best


def read(path):
    line = open(path).read()
    get = lambda k: float(re.search(k + r"=(\S+)", line).group(1))
    return get("messages_per_rank_step"), get("bytes_per_rank_step"), get("collectives_per_step")


def main():
    rate1 = float(sys.argv[1])
    tau = 1.0 / rate1
    counts = {p: read(f"{sys.argv[2]}/comm_np{p}.txt") for p in (2, 4, 8)}
    # Bytes per rank scale with the cut faces per brick: fit bytes = k_b * cut(P) over the measured P.
    k_b = sum(counts[p][1] * bricks(p)[0] for p in counts) / sum(bricks(p)[0] ** 2 for p in counts)
    # Reductions per substep: those measured (the rebuild decision) plus the plates' force sum and
    # the servo's stiffness of a shear-cell case, which the dry peer bed has not.
    coll = max(c[2] for c in counts.values()) + 2
    serial_images = k_b * (2 * LX + 2 * LY) / 168 / N  # periodic images of one process, per particle

    def messages(p):
        bx, by = bricks(p)[1]
        return counts[8][0] * ((bx > 1) + (by > 1)) / 2  # the 4 x 2 run splits both axes

    def exchange_seconds(p, bytes_):
        # The share of a brick's faces off its node: none within one node; an 8 x 8 block per node
        # has 1/8 of its bricks' faces on its edge.
        off = 0.0 if p <= CORES_PER_NODE else 1.0 / 8
        return bytes_ * ((1 - off) / BETA_NODE + off / BETA_NET)

    def network(p):  # the bandwidth of a collective's or a gather's largest message
        return BETA_NODE if p <= CORES_PER_NODE else BETA_NET

    def step(p, n):
        cut, _ = bricks(p)
        ghosts = k_b * cut / 168 / (n / p) if p > 1 else serial_images
        force = tau * n / p * (1 + KAPPA * ghosts) / (1 + KAPPA * serial_images)
        if p == 1:
            return force + T_SOLVE / SUBSTEPS
        p2p = messages(p) * ALPHA + exchange_seconds(p, k_b * cut)
        reductions = coll * ALPHA * 2 * math.log2(p)
        fluid = T_SOLVE / SUBSTEPS + (2 * ALPHA * math.log2(p) + 2 * DEPOSIT_BYTES / network(p)) / SUBSTEPS
        gather = n * GATHER_BYTES / network(p) / SAMPLE_EVERY
        return force + p2p + reductions + fluid + gather

    print(f"measured: 1 rank {rate1:.3g} particle-steps/s (tau {tau * 1e9:.0f} ns); bytes per rank-step "
          + ", ".join(f"{p}: {c[1]:.0f}" for p, c in counts.items()) + f"; fit {k_b:.3g} bytes per m of cut face; "
          f"{coll:.1f} reductions per substep")
    print("\n| ranks | bricks | ghosts per local | substep (us) | strong efficiency | weak efficiency (1630 per rank) |")
    print("|---|---|---|---|---|---|")
    t1 = step(1, N)
    below = None
    for p in [1, 2, 4, 8, 16, 32, 64, 128, 256, 512, 1024]:
        t = step(p, N)
        e = t1 / (p * t)
        if below is None and e < 0.7:
            below = p
        # Weak: the 8 x 8 split's brick (1630 particles) on every rank, the box sqrt(P) x sqrt(P)
        # bricks (its faces' traffic as at 64 ranks), the grid grown with the box (replicated: its
        # solve and its deposit's sum grow with P).
        n0, cut64 = N / 64, bricks(64)[0]
        g64 = k_b * cut64 / 168 / n0
        t_w1 = tau * n0 * (1 + KAPPA * g64) / (1 + KAPPA * serial_images) + T_SOLVE / 64 / SUBSTEPS
        t_w = t_w1 + (T_SOLVE / 64 * (p - 1)) / SUBSTEPS
        if p > 1:
            t_w += messages(64) * ALPHA + exchange_seconds(p, k_b * cut64) + coll * ALPHA * 2 * math.log2(p)
            t_w += 2 * DEPOSIT_BYTES * p / 64 / network(p) / SUBSTEPS + n0 * p * GATHER_BYTES / network(p) / SAMPLE_EVERY
        weak = t_w1 / t_w
        cut, (bx, by) = bricks(p)
        ghosts = k_b * cut / 168 / (N / p) if p > 1 else serial_images
        print(f"| {p} | {bx} x {by} | {ghosts:.2f} | {t * 1e6:.0f} | {e:.2f} | {weak:.2f} |")
    print(f"\nstrong efficiency below 70 % from {below} ranks (full-size layer, {N} particles)")

    print("\n| nodes (64 cores) | calibration: ranks per case, wall | pressurization: ranks per case, wall | study |")
    print("|---|---|---|---|")
    for nodes in (1, 4, 16):
        cores = 64 * nodes
        total = 0
        cells = []
        for stage, seconds in (("calibration", CALIBRATION_S), ("pressurization", PRESSURIZATION_S)):
            hours = [s * H_PER_S[stage] for s in seconds]
            best = None
            for r in [2 ** k for k in range(0, 11)]:
                if r > cores:
                    break
                jobs = cores // r
                speed = t1 / step(r, N)
                slots = [0.0] * jobs
                for h in sorted(hours, reverse=True):
                    slots[slots.index(min(slots))] += h / speed
                wall = max(slots)
                if best is None or wall < best[0]:
                    best = (wall, r)
            total += best[0]
            cells.append(f"{best[1]} ({cores // best[1]} at once), {best[0]:.1f} h")
        print(f"| {nodes} | {cells[0]} | {cells[1]} | {total:.1f} h |")

    stages = [[PACKING_S * H_PER_S["packing"]], [s * H_PER_S["calibration"] for s in CALIBRATION_S],
              [s * H_PER_S["pressurization"] for s in PRESSURIZATION_S]]
    for ranks, nodes_per_job in ((256, 4), (64, 1)):
        speed = t1 / step(ranks, N)
        print(f"\none case over {ranks} ranks ({nodes_per_job} node(s) x 64): {speed:.1f} times one rank; "
              f"the longest job {max(max(s) for s in stages) / speed:.2f} h")
        print("\n| jobs in the queue at once (--jobs) | nodes in use | packing | calibration | pressurization | study, running | node-hours |")
        print("|---|---|---|---|---|---|---|")
        for jobs in (1, 2, 4, 18):
            walls = []
            for hours in stages:
                slots = [0.0] * jobs
                for h in sorted(hours, reverse=True):
                    slots[slots.index(min(slots))] += h / speed
                walls.append(max(slots))
            node_hours = sum(sum(h) for h in stages) / speed * nodes_per_job
            shown = [f"{w * 60:.0f} min" if w < 1 else f"{w:.1f} h" for w in walls]
            print(f"| {jobs} | {jobs * nodes_per_job} | {shown[0]} | {shown[1]} | {shown[2]} | {sum(walls):.1f} h | {node_hours:.0f} |")

if __name__ == "__main__":
    main()
