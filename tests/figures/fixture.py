"""A tiny synthetic pressurization study for the figure tests: case folders with the files the
figures read (the probes' CSVs, failure.json, failure_snapshots.json, writer.vtk's collections
and PolyData written as plugins/io-vtk writes them: base64 binary, UInt64 headers)."""
import base64
import json
import math
import pathlib

import numpy as np

D = 1e-3  # particle diameter, m
NX, NY, NZ = 12, 3, 8  # lattice; the bottom and top layers are plate members
TIMES = np.round(np.arange(0.0, 0.0605, 0.001), 6)  # probe samples, s
BINS = 8


def _data_array(name, values, components=1):
    values = np.ascontiguousarray(values)
    kind = "Float64" if values.dtype.kind == "f" else "Int64"
    raw = values.astype("<f8" if kind == "Float64" else "<i8").tobytes()
    block = np.array([len(raw)], dtype="<u8").tobytes() + raw
    return (f'<DataArray type="{kind}" Name="{name}" NumberOfComponents="{components}" format="binary">\n'
            f'{base64.b64encode(block).decode()}\n</DataArray>\n')


def write_vtp(path, points, cells_kind, connectivity, offsets, point_data=(), cell_data=()):
    n_cells = len(offsets)
    text = ['<?xml version="1.0"?>\n<VTKFile type="PolyData" version="1.0" byte_order="LittleEndian" '
            'header_type="UInt64">\n<PolyData>\n',
            f'<Piece NumberOfPoints="{len(points)}" NumberOfVerts="{n_cells if cells_kind == "Verts" else 0}" '
            f'NumberOfLines="{n_cells if cells_kind == "Lines" else 0}" NumberOfStrips="0" NumberOfPolys="0">\n',
            "<Points>\n", _data_array("Points", np.asarray(points, float).ravel(), 3), "</Points>\n<PointData>\n"]
    text += [_data_array(n, v, c) for n, v, c in point_data]
    text += ["</PointData>\n<CellData>\n"] + [_data_array(n, v, c) for n, v, c in cell_data]
    text += [f"</CellData>\n<{cells_kind}>\n", _data_array("connectivity", np.asarray(connectivity, np.int64)),
             _data_array("offsets", np.asarray(offsets, np.int64)), f"</{cells_kind}>\n</Piece>\n</PolyData>\n"
             "</VTKFile>\n"]
    pathlib.Path(path).write_text("".join(text))


def write_pvd(path, times, files):
    lines = ['<?xml version="1.0"?>\n<VTKFile type="Collection" version="0.1">\n<Collection>\n']
    lines += [f'<DataSet timestep="{t:.9e}" part="0" file="{f}"/>\n' for t, f in zip(times, files)]
    pathlib.Path(path).write_text("".join(lines) + "</Collection>\n</VTKFile>\n")


def _snapshot(folder, k, t, rng):
    """Particles on a jittered lattice and contacts between lattice neighbours at time t."""
    grid = np.stack(np.meshgrid(np.arange(NX), np.arange(NY), np.arange(NZ), indexing="ij"), -1).reshape(-1, 3)
    pos = (grid + 0.5) * D + rng.normal(0, 0.02 * D, grid.shape)
    n = len(pos)
    motion = np.where((grid[:, 2] == 0) | (grid[:, 2] == NZ - 1), 2, 0)
    radius = np.full(n, 0.5 * D)
    index = {tuple(g): i for i, g in enumerate(grid)}
    pairs = [(i, index[tuple(g + o)]) for i, g in enumerate(grid) for o in ((1, 0, 0), (0, 1, 0), (0, 0, 1))
             if tuple(g + o) in index]
    coordination = np.zeros(n, dtype=np.int64)
    for i, j in pairs:
        if motion[i] == 0 and motion[j] == 0:
            coordination[i] += 1
            coordination[j] += 1
    rotation = np.abs(rng.normal(0, 0.01 + 0.2 * t, n))
    write_vtp(folder / "vtk" / f"particles_{k:06d}.vtp", pos, "Verts", np.arange(n), np.arange(1, n + 1),
              [("radius", radius, 1), ("rotation", rotation, 1), ("rotation_angle", 0.5 * rotation, 1),
               ("coordination", coordination, 1), ("motion", motion.astype(np.int64), 1)])
    fn = rng.lognormal(0.0, 0.8, len(pairs))
    ratio = fn / fn.mean()
    ends = np.array([[pos[i], pos[j]] for i, j in pairs]).reshape(-1, 3)
    write_vtp(folder / "vtk" / f"contacts_{k:06d}.vtp", ends, "Lines", np.arange(2 * len(pairs)),
              2 * np.arange(1, len(pairs) + 1),
              cell_data=[("normal_force", fn, 1), ("normal_force_ratio", ratio, 1),
                         ("log10_normal_force_ratio", np.log10(ratio), 1)])
    return len(pairs)


def _csv(path, header, rows):
    with open(path, "w") as f:
        f.write(",".join(header) + "\n")
        for r in rows:
            f.write(",".join(str(v) for v in r) + "\n")


def make_case(root, rate, ratio, top, window=True, vtk="failure", labelled_fabric=True, seed=0):
    """One case folder under root. window: failure.json has a window at 0.03-0.035 s (else only
    a slip onset at 0.03 s); vtk: "failure" (three failure snapshots), "regular" (snapshots
    every 10 ms, no failure_snapshots.json) or None; labelled_fabric: histogram rows labelled
    pre/during/post_failure (else scheduled rows every 10 ms)."""
    rng = np.random.default_rng(seed)
    folder = pathlib.Path(root) / f"rate-{rate}_ratio-{ratio}_top-{top}"
    (folder / "vtk").mkdir(parents=True, exist_ok=True)
    t_on, t_end = 0.03, 0.035
    w = [{"start_time_s": t_on, "end_time_s": t_end, "detected_time_s": 0.032}] if window else []
    (folder / "failure.json").write_text(json.dumps({"windows": w, "slip_onset": {"time_s": t_on}}))
    strain = np.where(TIMES < 0.02, 0.0005 * TIMES / 0.02, 0.5 * (TIMES - 0.02))
    _csv(folder / "shear.csv", ["time_s", "shear_strain", "mu_app"], [(t, g, 0.35) for t, g in zip(TIMES, strain)])
    iv = 10.0 ** rng.uniform(-9, -6, len(TIMES))
    mu = 0.3 + 0.1 * iv / (iv + 1e-7) + rng.normal(0, 0.005, len(TIMES))
    _csv(folder / "rheology.csv", ["time_s", "viscous_number", "mu_app"], zip(TIMES, iv, mu))
    rows = []
    for t in TIMES:
        for b in range(BINS):
            z = (b + 0.5) / BINS
            n = 0.41 + 0.01 * math.sin(6 * z + 100 * t)
            rows.append((t, b, z * NZ * D, z, 1 - n, n, n - 0.41, -1e-3 * math.sin(9 * z) * t, 1e-6 * t * (1 + z),
                         0.01 * math.sin(5 * z) * t * 10, 1e-6 * t * 1e8 * (1 - 0.3 * z) / 1e8))
    _csv(folder / "layer_profiles.csv", ["time_s", "bin", "z_m", "z_over_H", "solid_fraction", "porosity",
                                         "porosity_change", "dilatancy", "pressure_Pa", "log10_k_ratio",
                                         "p_over_E"], rows)
    _csv(folder / "coordination.csv", ["time_s", "particles", "contacts", "Z", "Z_m", "rattlers"],
         [(t, NX * NY * NZ, 500, 4.1, 4.5 - t, 10) for t in TIMES])
    fab = ["time_s", "a_c", "theta_c_rad", "a_F", "theta_F_rad", "a_s", "theta_s_rad"]
    _csv(folder / "fabric.csv", fab, [(t, 0.25 - t, 2.4, 0.55 - t, 2.38, 0.62 - 2 * t, 2.39) for t in TIMES])
    labels = {"pre_failure": t_on - 0.01, "during_failure": 0.032, "post_failure": t_end + 0.01}
    hist_times = labels.items() if labelled_fabric else [("scheduled", t) for t in np.arange(0.0, 0.06, 0.01)]
    hist = []
    for label, t in hist_times:
        for b in range(18):
            lo, hi = b * math.pi / 18, (b + 1) * math.pi / 18
            c = 1 + 0.3 * math.cos(2 * (0.5 * (lo + hi) - 2.4))
            hist.append((round(t, 6), label, b, lo, hi, int(100 * c), c / 18, int(30 * c * c), 2 * c * c, c * c / 18))
    _csv(folder / "fabric_histogram.csv", ["time_s", "label", "bin", "theta_low_rad", "theta_high_rad", "contacts",
                                           "contact_fraction", "strong_contacts", "force_N", "force_fraction"], hist)
    if vtk is not None:
        snap_times = [0.0] + (list(labels.values()) if vtk == "failure" else [0.01, 0.02, 0.03, 0.04, 0.05])
        for k, t in enumerate(snap_times):
            _snapshot(folder, k, t, rng)
        for kind in ("particles", "contacts"):
            write_pvd(folder / f"{kind}.pvd", snap_times, [f"vtk/{kind}_{k:06d}.vtp" for k in range(len(snap_times))])
        if vtk == "failure":
            snaps = [{"model": "/writers/0", "type": "vtk", "label": lab, "target_time_s": t, "time_s": t}
                     for lab, t in labels.items()]
            (folder / "failure_snapshots.json").write_text(json.dumps({"source": "/probes/0", "snapshots": snaps}))
    return folder
