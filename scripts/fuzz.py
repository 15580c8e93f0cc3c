#!/usr/bin/env python3
"""Seeded fuzzing of everything quicksand reads: the shipped cases (docs/examples/*.json), the
shipped studies (docs/studies/*/), `--set` values, a checkpoint of a tiny run, and a small CSV and
LAMMPS data particle file. Each mutant (a value or type change, a deletion, deep nesting, a huge
number, a duplicate key, a bit flip, a truncation, ...) is given to the built CLI under a timeout,
and the outcome is checked:

  - no death by a signal, no timeout;
  - an exit code in the documented set for that command (validate: 0, 2, 4; run: 0, 2, 3, 4;
    study --dry-run: 0, 2, 4) -- 5 (an internal error) is a finding;
  - every refusal (exit 2) names where: "config error: SOURCE at /POINTER" (for a data file the
    file, and its line where the reader knows it); exit 4 names the library;
  - a refusal writes nothing: no output folder.

Usage: fuzz.py --cli build/bin/quicksand [--count N] [--seed S] [--work DIR] [--classes a,b]
       [--allow CLASS,...] [--timeout SECONDS] [--report FILE]
Prints one line per finding and a table per input class; exits 1 when a class not named in
--allow has a finding. docs/reliability.md#the-fuzz-test records a long run's counts.
"""
import argparse
import collections
import copy
import json
import os
import random
import re
import resource
import shutil
import signal
import subprocess
import sys
import time

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
EXAMPLES = os.path.join(ROOT, "docs", "examples")
STUDIES = os.path.join(ROOT, "docs", "studies")
SHORT = ["--set", "/run/duration=2e-4", "--set", "/run/output/progress=none"]

# ---------------------------------------------------------------------------------------------
# JSON mutations


def paths(doc, here=()):
    """Every place in the document, as a tuple of keys and indices."""
    yield here
    if isinstance(doc, dict):
        for k, v in doc.items():
            yield from paths(v, here + (k,))
    elif isinstance(doc, list):
        for i, v in enumerate(doc):
            yield from paths(v, here + (i,))


def get(doc, path):
    for p in path:
        doc = doc[p]
    return doc


def put(doc, path, value):
    if not path:
        return value
    get(doc, path[:-1])[path[-1]] = value
    return doc


def pointer(path):
    return "".join("/" + str(p).replace("~", "~0").replace("/", "~1") for p in path)


HUGE = ["1e400", "-1e400", "1e308", "-1e308", "5e-324", "123456789012345678901234567890", "-0"]


def new_value(rng, old):
    """A different value, often of another type, sometimes absurd."""
    choice = rng.randrange(14)
    if choice == 0:
        return None
    if choice == 1:
        return not old if isinstance(old, bool) else True
    if choice == 2:
        return rng.choice([0, -1, 1, 2**31, 2**63 - 1, -(2**63)])
    if choice == 3:
        return rng.choice([1e-300, 1e300, -1e300, 1e-12, 1e12, 0.5])
    if choice == 4 and isinstance(old, (int, float)) and not isinstance(old, bool):
        return old * rng.choice([-1, 0, 10, 1e6, 1e-6, 1e20])
    if choice == 5:
        return ""
    if choice == 6:
        return rng.choice(["x", "none", "../../etc/passwd", "a" * 300, "\u0000\u0001\u007f", "é€\U0001F600"])
    if choice == 7:
        return "a" * rng.choice([256, 5000, 100000])
    if choice == 8:
        return []
    if choice == 9:
        return {}
    if choice == 10:
        return [old, old]
    if choice == 11:
        return {"type": "nonexistent"}
    if choice == 12 and isinstance(old, list):  # not x1000: 1000 copies of a 1000-sphere source is a big run, not a bug
        return old * rng.choice([0, 3, 10])
    if choice == 13 and isinstance(old, str):
        return old + rng.choice(["x", "\u0000", " ", "/", "~"])
    return rng.choice([None, 0, "x", [], {}])


def mutate_json(rng, doc):
    """(operation, text of the mutant) for a JSON document."""
    doc = copy.deepcopy(doc)
    places = list(paths(doc))
    op = rng.choice(["value", "value", "value", "delete", "add_key", "deep", "huge", "duplicate", "bitflip",
                     "truncate", "control", "deep_text"])
    path = rng.choice(places)
    if op == "value":
        return op, json.dumps(put(doc, path, new_value(rng, get(doc, path))), ensure_ascii=rng.random() < 0.5)
    if op == "delete" and path:
        del get(doc, path[:-1])[path[-1]]
        return op, json.dumps(doc)
    if op == "add_key":
        target = get(doc, path)
        if isinstance(target, dict):
            target[rng.choice(["typo", "tpye", "x" * 200, "", "a/b", "~"])] = 1
        return op, json.dumps(doc)
    if op == "deep":
        depth = rng.choice([65, 1000, 100000, 1000000])
        mark = "@@DEEP@@"
        text = json.dumps(put(doc, path, mark))
        opener, closer = ("[", "]") if rng.random() < 0.5 else ('{"a":', "}")
        return op, text.replace('"' + mark + '"', opener * depth + "1" + closer * depth, 1)
    if op == "huge":
        mark = "@@HUGE@@"
        text = json.dumps(put(doc, path, mark))
        return op, text.replace('"' + mark + '"', rng.choice(HUGE), 1)
    if op == "duplicate":
        text = json.dumps(doc)
        objects = [m.start() for m in re.finditer(r"\{\"", text)]
        if objects:
            at = rng.choice(objects) + 1
            end = text.index('"', at + 1)
            key = text[at:end + 1]
            text = text[:at] + key + ": 0, " + text[at:]
        return op, text
    text = json.dumps(doc, indent=2)
    if op == "bitflip":
        data = bytearray(text.encode())
        for _ in range(rng.randint(1, 4)):
            i = rng.randrange(len(data))
            data[i] ^= 1 << rng.randrange(8)
        return op, data.decode("latin-1")
    if op == "truncate":
        return op, text[: rng.randrange(len(text))]
    if op == "control":
        i = rng.randrange(len(text))
        return op, text[:i] + rng.choice(["\u0000", "\u0007", "\\u0000", "\ufeff", "\r", "\udcff"]) + text[i:]
    # deep_text: an unbalanced run of brackets somewhere
    i = rng.randrange(len(text))
    return "deep_text", text[:i] + "[" * rng.choice([100, 100000]) + text[i:]


def write_text(path, text):
    with open(path, "w", encoding="utf-8", errors="surrogateescape") as f:
        f.write(text)


def random_set(rng, doc):
    """A hostile --set argument for `doc`."""
    places = [p for p in paths(doc) if p]
    path = list(rng.choice(places))
    kind = rng.randrange(6)
    if kind == 0:  # an index far past the end of an array
        arrays = [p for p in places if isinstance(get(doc, p), list)]
        if arrays:
            path = list(rng.choice(arrays)) + [rng.choice([1000, 100000000, 2**64, 2**70])]
    elif kind == 1:
        path.append(rng.choice(["-", "0", "new", "~2", ""]))
    value = rng.choice(HUGE + ["[" * 1000 + "]" * 1000, '{"a":1,"a":2}', "null", '"x"', "[]", "{}", "nan", "1e-400",
                               '"a\\u0000b"', "0x10", "-", "true"])  # argv holds no NUL: an escaped one
    return "{}={}".format(pointer(path), value)


# ---------------------------------------------------------------------------------------------
# Running and judging one mutant

Result = collections.namedtuple("Result", "klass op command code seconds err finding")


MEMORY_LIMIT = [0]  # bytes of address space per mutant's process; 0: none (ASan reserves terabytes)


def limit_memory():
    if MEMORY_LIMIT[0]:
        resource.setrlimit(resource.RLIMIT_AS, (MEMORY_LIMIT[0], MEMORY_LIMIT[0]))


def judge(klass, op, command, cwd, allowed, output, timeout):
    start = time.monotonic()
    try:
        p = subprocess.run(command, cwd=cwd, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, timeout=timeout,
                           start_new_session=True, preexec_fn=limit_memory)
        code, err = p.returncode, p.stderr.decode("utf-8", "replace")
    except subprocess.TimeoutExpired as e:
        code, err = "timeout", (e.stderr or b"").decode("utf-8", "replace")
    seconds = time.monotonic() - start
    finding = ""
    if code == "timeout":
        finding = "no answer within {} s".format(timeout)
    elif code < 0:
        finding = "killed by {}".format(signal.Signals(-code).name)
    elif code not in allowed:
        finding = "exit {} (allowed: {})".format(code, ", ".join(map(str, sorted(allowed))))
    elif code == 2:
        if not re.search(r"^config error: .+ at /", err, re.M):
            finding = "a refusal without a place"
        elif output and os.path.exists(output):
            finding = "a refusal wrote its output folder"
    elif code == 4 and "plugin error: " not in err:
        finding = "a plugin refusal without the library"
    if "\x00" in err:
        finding = finding or "a NUL in the message"
    return Result(klass, op, command, code, seconds, err.strip().splitlines()[:3], finding)


class Fuzzer:
    def __init__(self, args):
        self.args = args
        self.cli = os.path.abspath(args.cli)
        self.rng = random.Random(args.seed)
        self.work = os.path.abspath(args.work)
        self.results = []
        shutil.rmtree(self.work, ignore_errors=True)
        os.makedirs(self.work)
        self.n = 0

    def fresh(self):
        self.n += 1
        d = os.path.join(self.work, "m{:05d}".format(self.n))
        os.makedirs(d)
        return d

    def record(self, r, folder):
        self.results.append(r)
        if not r.finding and not self.args.keep:
            shutil.rmtree(folder, ignore_errors=True)

    # each input class -------------------------------------------------------------------------
    def cases(self):
        files = sorted(f for f in os.listdir(EXAMPLES) if f.endswith(".json"))
        name = self.rng.choice(files)
        with open(os.path.join(EXAMPLES, name)) as f:
            doc = json.load(f)
        op, text = mutate_json(self.rng, doc)
        d = self.fresh()
        write_text(os.path.join(d, "case.json"), text)
        if self.rng.random() < 0.25 and name == "free_fall.json":  # a short run of the cheap one
            cmd = [self.cli, "run", "case.json", "--output", "out"] + SHORT
            self.record(judge("case", op, cmd, d, {0, 2, 3, 4}, os.path.join(d, "out"), self.args.timeout), d)
        else:
            cmd = [self.cli, "validate", "case.json"]
            self.record(judge("case", op, cmd, d, {0, 2, 4}, None, self.args.timeout), d)

    def sets(self):
        name = self.rng.choice(sorted(f for f in os.listdir(EXAMPLES) if f.endswith(".json")))
        with open(os.path.join(EXAMPLES, name)) as f:
            doc = json.load(f)
        d = self.fresh()
        shutil.copy(os.path.join(EXAMPLES, name), os.path.join(d, "case.json"))
        cmd = [self.cli, "validate", "case.json", "--set", random_set(self.rng, doc)]
        self.record(judge("set", "set", cmd, d, {0, 2, 4}, None, self.args.timeout), d)

    def studies(self):
        study = self.rng.choice(["reduced", "full"])
        d = self.fresh()
        for f in os.listdir(os.path.join(STUDIES, study)):
            shutil.copy(os.path.join(STUDIES, study, f), d)
        with open(os.path.join(d, "study.json")) as f:
            doc = json.load(f)
        target = "study.json" if self.rng.random() < 0.7 else self.rng.choice(
            [f for f in os.listdir(d) if f.endswith(".json") and f != "study.json"])
        if target != "study.json":
            with open(os.path.join(d, target)) as f:
                doc = json.load(f)
        op, text = mutate_json(self.rng, doc)
        write_text(os.path.join(d, target), text)
        cmd = [self.cli, "study", "study.json", "--dry-run"]
        self.record(judge("study", op, cmd, d, {0, 2, 4}, os.path.join(d, "study_output"), self.args.timeout), d)

    def checkpoint_seed(self):
        """A tiny run with a checkpoint: 8 spheres, Hertz-Mindlin, 20 steps."""
        d = os.path.join(self.work, "seed_checkpoint")
        os.makedirs(d)
        case = {"run": {"duration": 2e-4, "dem": {"time_step": 1e-5}, "output": {"every": 1e-4, "progress": "none"},
                        "checkpoint": {"every": 1e-4}},
                "materials": {"glass": {"density": 2500, "youngs_modulus": 1e8, "poisson_ratio": 0.23}},
                "sources": [{"type": "lattice", "material": "glass", "diameter": 0.001, "counts": [2, 2, 2]}],
                "contact": {"type": "hertz_mindlin"},
                "probes": [{"type": "template_energy"}]}
        with open(os.path.join(d, "case.json"), "w") as f:
            json.dump(case, f)
        subprocess.run([self.cli, "run", "case.json", "--output", "out"], cwd=d, check=True, timeout=60,
                       stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
        points = sorted(os.listdir(os.path.join(d, "out", "checkpoints")))
        with open(os.path.join(d, "out", "checkpoints", points[0]), "rb") as f:
            return os.path.join(d, "case.json"), f.read()

    def checkpoints(self):
        if not hasattr(self, "seed_qsc"):
            self.seed_case, self.seed_qsc = self.checkpoint_seed()
        data = bytearray(self.seed_qsc)
        op = self.rng.choice(["bitflip", "truncate", "garbage", "count"])
        if op == "bitflip":
            for _ in range(self.rng.randint(1, 3)):
                i = self.rng.randrange(len(data))
                data[i] ^= 1 << self.rng.randrange(8)
        elif op == "truncate":
            data = data[: self.rng.randrange(len(data))]
        elif op == "garbage":
            data += bytes(self.rng.randrange(256) for _ in range(self.rng.randint(1, 64)))
        else:  # a 64-bit count (any aligned word) set huge
            i = self.rng.randrange(len(data) // 8) * 8
            data[i:i + 8] = self.rng.choice([2**32, 2**63, 2**64 - 1, 1]).to_bytes(8, "little")
        d = self.fresh()
        shutil.copy(self.seed_case, os.path.join(d, "case.json"))
        with open(os.path.join(d, "step.qsc"), "wb") as f:
            f.write(data)
        cmd = [self.cli, "run", "case.json", "--restart", "step.qsc", "--output", "out", "--set", "/run/duration=3e-4"]
        # A checkpoint carries its length and checksum: any change is refused (exit 2, nothing
        # written); only a mutation that left the bytes as they were may run.
        allowed = {0} if bytes(data) == self.seed_qsc else {2}
        self.record(judge("checkpoint", op, cmd, d, allowed, os.path.join(d, "out"), self.args.timeout), d)

    def particle_file(self, kind):
        rows = [(0.0005 + 0.0012 * i, 0.0005 + 0.0012 * j, 0.0005 + 0.0012 * k) for i in range(3) for j in range(3)
                for k in range(3)]
        if kind == "csv":
            text = "x,y,z,diameter\n" + "".join("{},{},{},0.001\n".format(*r) for r in rows)
            source = {"type": "csv", "file": "spheres.csv", "material": "glass"}
        else:
            text = ("LAMMPS data file\n\n{} atoms\n1 atom types\n\n0 0.004 xlo xhi\n0 0.004 ylo yhi\n0 0.004 zlo zhi\n\n"
                    "Atoms # sphere\n\n".format(len(rows)) +
                    "".join("{} 1 0.001 2500 {} {} {}\n".format(n + 1, *r) for n, r in enumerate(rows)))
            source = {"type": "lammps_data", "file": "spheres.data", "material": "glass"}
        return text, source

    def particles(self):
        kind = self.rng.choice(["csv", "lammps_data"])
        text, source = self.particle_file(kind)
        lines = text.splitlines(keepends=True)
        op = self.rng.choice(["number", "number", "delete_line", "duplicate_line", "truncate", "bitflip", "garbage"])
        if op == "number":
            numbers = [m for m in re.finditer(r"-?\d+(\.\d+)?(e-?\d+)?", text)]
            m = self.rng.choice(numbers)
            text = text[:m.start()] + self.rng.choice(["nan", "inf", "-1", "0", "1e400", "1.0e-3abc", "", "1e300",
                                                     "4294967296", "-0.001"]) + text[m.end():]
        elif op == "delete_line":
            del lines[self.rng.randrange(len(lines))]
            text = "".join(lines)
        elif op == "duplicate_line":
            i = self.rng.randrange(len(lines))
            lines.insert(i, lines[i])
            text = "".join(lines)
        elif op == "truncate":
            text = text[: self.rng.randrange(len(text))]
        elif op == "bitflip":
            data = bytearray(text.encode())
            i = self.rng.randrange(len(data))
            data[i] ^= 1 << self.rng.randrange(8)
            text = data.decode("latin-1")
        else:
            text += "\x00" * self.rng.randint(1, 8) + "garbage\n"
        d = self.fresh()
        write_text(os.path.join(d, source["file"]), text)
        case = {"run": {"duration": 1e-4, "dem": {"time_step": 1e-5}, "output": {"every": 1e-4, "progress": "none"}},
                "domain": {"lower": [0, 0, 0], "upper": [0.004, 0.004, 0.004], "periodic": [True, True, False]},
                "materials": {"glass": {"density": 2500, "youngs_modulus": 1e8, "poisson_ratio": 0.23}},
                "sources": [source], "contact": {"type": "hertz_mindlin"}}
        with open(os.path.join(d, "case.json"), "w") as f:
            json.dump(case, f)
        cmd = [self.cli, "run", "case.json", "--output", "out"]
        self.record(judge("particles", kind + ":" + op, cmd, d, {0, 2, 3}, os.path.join(d, "out"), self.args.timeout), d)

    def run(self):
        classes = {"case": self.cases, "set": self.sets, "study": self.studies, "checkpoint": self.checkpoints,
                   "particles": self.particles}
        chosen = [c for c in self.args.classes.split(",") if c]
        for k in range(self.args.count):
            classes[chosen[k % len(chosen)]]()


def report(results, allow, out):
    by_class = collections.OrderedDict()
    for r in results:
        by_class.setdefault(r.klass, []).append(r)
    failed = False
    print("class       mutants  exit 0  exit 2  exit 3  exit 4  other  findings  slowest (s)", file=out)
    for klass, rs in by_class.items():
        codes = collections.Counter(r.code for r in rs)
        other = sum(n for c, n in codes.items() if c not in (0, 2, 3, 4))
        findings = [r for r in rs if r.finding]
        print("{:10s}  {:7d}  {:6d}  {:6d}  {:6d}  {:6d}  {:5d}  {:8d}  {:11.2f}".format(
            klass, len(rs), codes[0], codes[2], codes[3], codes[4], other, len(findings), max(r.seconds for r in rs)),
            file=out)
        if findings and klass not in allow:
            failed = True
    for r in results:
        if r.finding:
            tag = "allowed for now" if r.klass in allow else "FINDING"
            print("{}: [{}/{}] {}: {}\n    {}".format(tag, r.klass, r.op, r.finding, " ".join(r.command[1:]),
                                                    " | ".join(r.err)[:300]), file=out)
    return failed


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--cli", required=True)
    ap.add_argument("--count", type=int, default=200)
    ap.add_argument("--seed", type=int, default=1)
    ap.add_argument("--work", default="fuzz_work")
    ap.add_argument("--classes", default="case,set,study,checkpoint,particles")
    ap.add_argument("--allow", default="", help="classes whose findings are reported but do not fail")
    ap.add_argument("--timeout", type=float, default=20)
    ap.add_argument("--keep", action="store_true", help="keep every mutant's folder, not only the findings'")
    ap.add_argument("--report", help="also write the report to this file")
    ap.add_argument("--memory-mb", type=int, default=4096,
                    help="address-space limit per mutant, MiB (ignored for a sanitizer build); 0: none")
    args = ap.parse_args()
    with open(args.cli, "rb") as f:
        sanitized = b"__asan_init" in f.read()
    MEMORY_LIMIT[0] = 0 if sanitized else args.memory_mb << 20
    if args.count < 0:
        ap.error("--count must be >= 0")
    fuzzer = Fuzzer(args)
    start = time.monotonic()
    fuzzer.run()
    allow = set(a for a in args.allow.split(",") if a)
    print("seed {}, {} mutants in {:.1f} s".format(args.seed, len(fuzzer.results), time.monotonic() - start))
    failed = report(fuzzer.results, allow, sys.stdout)
    if args.report:
        with open(args.report, "w") as f:
            report(fuzzer.results, allow, f)
    sys.exit(1 if failed else 0)


if __name__ == "__main__":
    main()
