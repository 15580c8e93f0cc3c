"""Figures 4, 5, 7 and 10 (apps/plot/figures/) from a tiny synthetic study (fixture.py): each
writes a PNG of the stated size and a side-car caption listing its inputs, takes its states from
the failure snapshots or falls back on the slip onset, and names the probe of a missing input.

Run by CTest (figures.micromechanics_roses_maps_rheology) with PYTHONPATH=apps/plot."""
import json
import pathlib
import struct
import tempfile
import unittest

import numpy as np

import fixture
from stub_study import StubStudy
from figures import fabric_roses, micromechanics, rheology_figure, zt_maps
from figures.missing import MissingInput
from figures.vtp_read import line_segments, read_collection, read_polydata


def png_size(path):
    """(width, height) of a PNG from its IHDR chunk; fails unless the file is a PNG."""
    data = pathlib.Path(path).read_bytes()[:24]
    assert data[:8] == b"\x89PNG\r\n\x1a\n", f"{path} is not a PNG"
    assert data[12:16] == b"IHDR"
    return struct.unpack(">II", data[16:24])


class Figures(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.tmp = tempfile.TemporaryDirectory()
        root = pathlib.Path(cls.tmp.name) / "study"
        # T1 undrained: a failure window, vtk failure snapshots, labelled fabric histograms.
        # T3 undrained: no window (slip onset 0.03 s), regular vtk snapshots every 10 ms and
        # scheduled histograms every 10 ms: the figures fall back on onset - 10 ms, onset, + 10 ms.
        # T1 drained: no window, no vtk.
        cls.folders = [fixture.make_case(root, 3360, 0.9, "undrained", seed=1),
                       fixture.make_case(root, 3360, 0.46, "undrained", window=False, vtk="regular",
                                         labelled_fabric=False, seed=2),
                       fixture.make_case(root, 3360, 0.9, "drained", window=False, vtk=None, seed=3)]
        cls.study = StubStudy(cls.folders)
        cls.out = pathlib.Path(cls.tmp.name) / "figures"

    @classmethod
    def tearDownClass(cls):
        cls.tmp.cleanup()

    def check_written(self, paths, name, size):
        figure, side = pathlib.Path(paths[0]), pathlib.Path(paths[1])
        self.assertEqual(figure.name, f"{name}.png")
        # The stated size: figsize x 150 dpi (savefig keeps the figure's size).
        self.assertEqual(png_size(figure), size)
        lines = side.read_text().splitlines()
        # The framework's side-car (apps/plot/figures/output.py): "NAME: caption", the inputs
        # indented, and a PNG's stated size.
        self.assertTrue(lines[0].startswith(f"{name}: Fig. "), lines[0])
        self.assertIn(f"size: {size[0]} x {size[1]} px", lines)
        inputs = [pathlib.Path(line.strip()) for line in lines[lines.index("inputs:") + 1:] if line.startswith("  ")]
        self.assertTrue(inputs)
        for p in inputs:
            self.assertTrue(p.is_file(), f"the side-car lists {p}, which does not exist")
        return lines[0], inputs

    def test_fig4_micromechanics_from_failure_snapshots_and_the_onset_fallback(self):
        caption, inputs = self.check_written(micromechanics.make(self.study, self.out, "png"),
                                             "fig4", (2460, 1200))  # 16.4 x 8 in
        self.assertIn("R3 T1 undrained: failure snapshots (failure_snapshots.json)", caption)
        self.assertIn("R3 T3 undrained: regular vtk snapshots nearest the references: no failure window", caption)
        # T1: the three failure snapshots at 0.02, 0.032, 0.045 s; T3: onset 0.03 s -+ 10 ms.
        for text in ("R3 T1 undrained during_failure t = 0.032 s", "R3 T3 undrained pre_failure t = 0.02 s",
                     "R3 T3 undrained post_failure t = 0.04 s"):
            self.assertIn(text, caption)
        self.assertIn("particles_000002.vtp", " ".join(p.name for p in inputs))

    def test_fig5_roses_from_labelled_rows_and_scheduled_fallback(self):
        caption, _ = self.check_written(fabric_roses.make(self.study, self.out, "png"),
                                        "fig5", (1890, 1035))  # 12.6 x 6.9 in
        self.assertIn("R3 T1 undrained from failure snapshots", caption)
        self.assertIn("R3 T3 undrained from scheduled histograms nearest the references", caption)
        # fabric.csv of the fixture has a_s = 0.62 - 2 t: at the pre-failure 0.02 s, 0.580.
        self.assertIn("pre t = 0.02 s (fabric.csv at 0.02 s): a_s = 0.580, a_F = 0.530, a_c = 0.230", caption)

    def test_fig7_maps_box_the_window_or_mark_the_onset_and_mask_d(self):
        caption, _ = self.check_written(zt_maps.make(self.study, self.out, "png"), "fig7",
                                        (1260, 1170))  # 8.4 x 7.8 in
        # The fixture's plate strain is 0.5 (t - 0.02 s) past 0.02 s: 0.01 at t = 0.04 s.
        self.assertIn("R3 T1 undrained: window 0.03-0.035 s boxed; D masked before t = 0.04 s", caption)
        self.assertIn("R3 T1 drained: no failure window: slip onset 0.03 s dashed", caption)

    def test_fig10_rheology_parameters_beside_the_figure(self):
        paths = rheology_figure.make(self.study, self.out, "png")
        self.check_written(paths, "fig10", (960, 720))  # 6.4 x 4.8 in
        record = json.loads(pathlib.Path(paths[2]).read_text())
        self.assertEqual(record["samples_used"], 3 * len(fixture.TIMES))  # every I_v > 0 in the fixture
        counts = sum(b["count"] for b in record["bins"])
        self.assertEqual(counts + record["dropped_samples"], record["samples_used"])
        for b in record["bins"]:
            self.assertEqual(b["drained"] + b["undrained"], b["count"])
            self.assertGreaterEqual(b["count"], 5)
        self.assertEqual(sorted(record["fit"]), ["I0", "at_bound", "mu1", "mu2", "n", "r2"])

    def test_missing_inputs_name_the_probe(self):
        with self.assertRaises(MissingInput) as e:
            micromechanics.load_case(self.folders[2])  # no vtk output
        self.assertEqual(e.exception.probe, "writer.vtk")
        empty = self.folders[2] / "fabric_histogram.csv"
        empty.write_text(empty.read_text().splitlines()[0] + "\n")  # header only
        with self.assertRaises(MissingInput) as e:
            fabric_roses.load_case(self.folders[2])
        self.assertEqual(e.exception.probe, "probe.fabric")
        (self.folders[2] / "layer_profiles.csv").rename(self.folders[2] / "moved.csv")
        try:
            with self.assertRaises(MissingInput) as e:
                zt_maps.load_case(self.folders[2])
            self.assertEqual(e.exception.probe, "probe.layer_profiles")
        finally:
            (self.folders[2] / "moved.csv").rename(self.folders[2] / "layer_profiles.csv")


class CaseFiles(unittest.TestCase):
    def test_a_file_being_written_and_a_case_not_run(self):
        from figures.case_files import need, read_csv
        with tempfile.TemporaryDirectory() as tmp:
            path = pathlib.Path(tmp) / "r.csv"
            path.write_text("time_s,mu_app,label\n0,0.3,a\n0.001,x,b\n0.002,0.3")  # last line cut short
            data = read_csv(path)
            self.assertEqual(len(data["time_s"]), 2)
            self.assertTrue(np.isnan(data["mu_app"][1]))
            self.assertEqual(list(data["label"]), ["a", "b"])
            with self.assertRaises(MissingInput) as e:
                need(pathlib.Path(tmp) / "rate-462_ratio-0.9_top-drained", "rheology.csv")
            self.assertEqual(e.exception.probe, "study")


class VtpRead(unittest.TestCase):
    def test_reads_what_the_io_vtk_encoding_holds(self):
        # The fixture writes the plugin's encoding (base64 of a UInt64 byte count and the
        # little-endian values); the reader gives the arrays back bit for bit.
        with tempfile.TemporaryDirectory() as tmp:
            pts = np.array([[0.0, 0.1, 0.2], [1e-3, 2e-3, 3e-3], [5.0, 6.0, 7.0]])
            path = pathlib.Path(tmp) / "c.vtp"
            fixture.write_vtp(path, pts, "Lines", [0, 1, 1, 2], [2, 4],
                              cell_data=[("normal_force", np.array([0.5, 2.0]), 1)])
            fixture.write_pvd(pathlib.Path(tmp) / "c.pvd", [0.0, 0.25], ["c.vtp", "c.vtp"])
            poly = read_polydata(path)
            np.testing.assert_array_equal(poly["points"], pts)
            np.testing.assert_array_equal(poly["cell_data"]["normal_force"], [0.5, 2.0])
            np.testing.assert_array_equal(line_segments(poly), [[pts[0], pts[1]], [pts[1], pts[2]]])
            self.assertEqual([t for t, _ in read_collection(pathlib.Path(tmp) / "c.pvd")], [0.0, 0.25])

    @unittest.skipUnless(__import__("importlib").util.find_spec("vtk"), "python3-vtk9 not installed")
    def test_vtk_reads_the_fixture_as_the_reader_does(self):
        # VTK's own XML reader takes the fixture's files (so they are the format writer.vtk
        # writes, io.vtk_read_by_vtk's check), and finds the same arrays as vtp_read, exactly.
        import vtk
        from vtk.util.numpy_support import vtk_to_numpy
        with tempfile.TemporaryDirectory() as tmp:
            folder = fixture.make_case(tmp, 3360, 0.9, "undrained", seed=4)
            for name, data, field in (("particles_000001.vtp", "point_data", "coordination"),
                                      ("contacts_000001.vtp", "cell_data", "log10_normal_force_ratio")):
                reader = vtk.vtkXMLPolyDataReader()
                reader.SetFileName(str(folder / "vtk" / name))
                reader.Update()
                out = reader.GetOutput()
                arrays = out.GetPointData() if data == "point_data" else out.GetCellData()
                ours = read_polydata(folder / "vtk" / name)
                np.testing.assert_array_equal(vtk_to_numpy(out.GetPoints().GetData()), ours["points"])
                np.testing.assert_array_equal(vtk_to_numpy(arrays.GetArray(field)), ours[data][field])


if __name__ == "__main__":
    unittest.main()
