// Physically impossible or absurd cases are refused before the run (exit 2, a pointer, the
// numbers, nothing written), `validate` refuses everything `run` would refuse before its first
// step, and a run that blows up ends as diverged (exit 3) instead of "completed".
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <chrono>
#include <fstream>
#include <sstream>

#include "cli_support.hpp"

namespace quicksand::test {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;
using ::testing::HasSubstr;

struct Refusal {
  Outcome run, validate;
  bool output_exists = false;
};

// Runs `doc` with `run` and with `validate`, in a fresh folder.
Refusal refuse(const json& doc, const std::string& extra = "") {
  TempDir dir("limits");
  dir.write("case.json", doc);
  Refusal r;
  r.run = run_shell(cli() + " run case.json " + extra, dir.path());
  r.output_exists = fs::exists(dir.path() / "case_output");
  r.validate = run_shell(cli() + " validate case.json " + extra, dir.path());
  return r;
}

// Refused alike by run and validate, with exit 2 and exactly `message`, and nothing written.
void expect_refused(const json& doc, const std::string& message, const std::string& extra = "") {
  const Refusal r = refuse(doc, extra);
  EXPECT_EQ(r.run.exit_code, 2) << r.run.err;
  EXPECT_EQ(r.run.err, message);
  EXPECT_EQ(r.validate.exit_code, 2) << r.validate.out;
  EXPECT_EQ(r.validate.err, r.run.err) << "validate and run must refuse alike";
  EXPECT_FALSE(r.output_exists) << "a refused case must write nothing";
}

// small_case() with Hertz-Mindlin contacts (small_case() has none, so no stability bound).
json hertz_case() {
  json c = small_case();
  c["contact"] = {{"type", "hertz_mindlin"}};
  return c;
}

// hertz_case() in a box periodic along x and y with a floor, as the examples are.
json boxed_case() {
  json c = hertz_case();
  c["domain"] = {{"lower", {0, 0, 0}}, {"upper", {0.004, 0.004, 0.01}}, {"periodic", {true, true, false}}};
  c["walls"] = {{{"point", {0, 0, 0}}, {"normal", {0, 0, 1}}, {"material", "glass"}}};
  return c;
}

// --- time steps -------------------------------------------------------------------------------

TEST(PhysicsLimits, AHertzStepAboveTheRayleighTimeIsRefused) {
  // d = 1 mm glass, rho 2500, E 1e8, nu 0.23: G = E / 2.46, T_R = pi R sqrt(rho/G) / (0.1631 nu
  // + 0.8766) = 1.348e-5 s; 1e-4 s is 7.42 times it.
  json c = hertz_case();
  c["run"]["dem"]["time_step"] = 1e-4;
  expect_refused(c,
                 "config error: case.json at /run/dem/time_step\n"
                 "  the DEM step 0.0001 s is 7.42 times the Rayleigh time of the smallest particle, the stability "
                 "bound of a Hertzian contact (1.348e-05 s)\n"
                 "  allowed: at most 1.348e-05 s; without /run/dem/time_step the step is chosen below it\n"
                 "  set /run/dem/allow_unstable_time_step to true to run it anyway (it will likely diverge)\n");
}

TEST(PhysicsLimits, AStepAtTheRayleighTimeRuns) {
  // Just below the bound is allowed: 1.3e-5 s < 1.348e-5 s.
  json c = hertz_case();
  c["run"]["dem"]["time_step"] = 1.3e-5;
  TempDir dir("limits");
  Outcome o;
  run_case(dir, "ok", c, &o);
  EXPECT_EQ(o.exit_code, 0) << o.err;
}

TEST(PhysicsLimits, ALinearSpringStepAboveAFifthOfTheContactTimeIsRefused) {
  // k_n = 1000 N/m, m = rho pi d^3 / 6 = 1.309e-6 kg: t_c = pi sqrt(m / 2 k_n) = 8.035e-5 s,
  // the bound t_c / 5 = 1.607e-5 s.
  json c = small_case();
  c["contact"] = {{"type", "linear_spring_dashpot"}, {"normal_stiffness", 1000}};
  c["run"]["dem"]["time_step"] = 1e-4;
  expect_refused(c,
                 "config error: case.json at /run/dem/time_step\n"
                 "  the DEM step 0.0001 s is 6.22 times the contact law's stability bound (1.607e-05 s)\n"
                 "  allowed: at most 1.607e-05 s; without /run/dem/time_step the step is chosen below it\n"
                 "  set /run/dem/allow_unstable_time_step to true to run it anyway (it will likely diverge)\n");
}

TEST(PhysicsLimits, TooManyStepsAreRefusedWithTheNumbers) {
  // 1e5 s at the default step 0.2 T_R = 2.695e-6 s is 3.71e10 steps, over the 1e9 limit.
  json c = small_case();
  c["run"]["duration"] = 1e5;
  expect_refused(c,
                 "config error: case.json at /run/duration\n"
                 "  the run would take 3.71e+10 DEM steps (1e+05 s at 2.695e-06 s a step), more than "
                 "/run/check/max_steps = 1e+09\n"
                 "  shorten /run/duration, or raise /run/check/max_steps if you mean it\n");
}

TEST(PhysicsLimits, ASourceBeyondTheMachinesMemoryIsRefusedAtOnce) {
  // 1e9 spheres at 1000 bytes each need 1 TB, more than any machine this runs on; the count is
  // known from the parameters, so nothing is made and the refusal takes well under a second.
  json c = small_case();
  c["sources"][0]["counts"] = {1000, 1000, 1000};
  const auto start = std::chrono::steady_clock::now();
  const Refusal r = refuse(c);
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  EXPECT_LT(seconds, 2.0) << "both commands together";
  EXPECT_EQ(r.run.exit_code, 2);
  EXPECT_THAT(r.run.err, HasSubstr("config error: case.json at /sources/0\n"
                                   "  1e+09 particles would need about 1e+03 GB of memory, more than this machine's"));
  EXPECT_THAT(r.run.err, HasSubstr("  1e+09 particles from this source, 0 before it; about 1000 bytes per particle\n"));
  EXPECT_EQ(r.validate.err, r.run.err);
  EXPECT_FALSE(r.output_exists);
}

TEST(PhysicsLimits, RandomSpheresThatCannotFitAreRefusedBeforePacking) {
  // 1e6 spheres of 1 mm fill 5.236e-4 m^3, 524 times the 1e-6 m^3 box.
  json c = small_case();
  c["sources"] = {{{"type", "random_spheres"}, {"material", "glass"}, {"count", 1000000}, {"mean_diameter", 1e-3},
                   {"lower", {0, 0, 0}}, {"upper", {0.01, 0.01, 0.01}}}};
  expect_refused(c,
                 "config error: case.json at /sources/0/count\n"
                 "  1000000 spheres of mean diameter 0.001 m fill at least 524 of the box's volume\n"
                 "  allowed: at most 0.64 (random close packing); random placement jams near 0.3\n"
                 "  enlarge the box (lower/upper) or place fewer spheres\n");
}

TEST(PhysicsLimits, RandomSpheresBeyondTheMemoryAreRefusedBeforePacking) {
  json c = small_case();
  c["sources"] = {{{"type", "random_spheres"}, {"material", "glass"}, {"count", 1000000000}, {"mean_diameter", 1e-3},
                   {"lower", {0, 0, 0}}, {"upper", {10, 10, 10}}}};
  const Refusal r = refuse(c);
  EXPECT_EQ(r.run.exit_code, 2);
  EXPECT_THAT(r.run.err, HasSubstr("at /sources/0\n  1e+09 particles would need about 1e+03 GB"));
  EXPECT_FALSE(r.output_exists);
}

// --- ranges, domain, plates, fluid limits -----------------------------------------------------

TEST(PhysicsLimits, AstronomicalValuesAreRefusedByTheSchemas) {
  json c = small_case();
  c["materials"]["glass"]["density"] = 1e30;
  expect_refused(c,
                 "config error: case.json at /materials/glass/density\n"
                 "  value 1e+30 is out of range\n"
                 "  allowed: a number > 0 and <= 100000 [kg/m^3]\n");
  c = small_case();
  c["sources"][0]["velocity"] = {0, 0, -1e9};
  expect_refused(c,
                 "config error: case.json at /sources/0/velocity/2\n"
                 "  value -1000000000.0 is out of range\n"
                 "  allowed: a number >= -10000 and <= 10000\n");
}

TEST(PhysicsLimits, AnInvertedBoxIsRefused) {
  json c = boxed_case();
  c["domain"]["upper"] = {0.004, 0.004, -0.01};
  expect_refused(c,
                 "config error: case.json at /domain/upper\n"
                 "  the box is inverted along z: upper -0.01 m < lower 0 m\n"
                 "  allowed: upper >= lower along every axis (upper > lower along a periodic one)\n");
}

TEST(PhysicsLimits, ParticlesOutsideAPeriodicBoxAreRefused) {
  // The lattice of 2 x 2 x 2 spheres of 1 mm starts at x = 0.0035: its second column, at
  // x = 0.0050, lies beyond the box's 0.004.
  json c = boxed_case();
  c["sources"][0]["lower"] = {0.003, 0, 0};
  expect_refused(c,
                 "config error: case.json at /sources/0\n"
                 "  particle 1 (tag 1) lies outside the box along x: its centre at 0.0045 m, the box from 0 to 0.004 m\n"
                 "  the axis is periodic: every centre must lie in [/domain/lower, /domain/upper]\n"
                 "  move the particles or enlarge /domain\n");
}

TEST(PhysicsLimits, ParticlesBehindAWallAreRefused) {
  json c = boxed_case();
  c["sources"][0]["lower"] = {0, 0, -0.0015};  // the lowest layer's centres at z = -0.001
  expect_refused(c,
                 "config error: case.json at /sources/0\n"
                 "  particle 0 (tag 0) lies behind /walls/0: its centre (0.0005, 0.0005, -0.001) m is 0.001 m behind the plane\n"
                 "  a wall pushes a particle behind it back at once, with an enormous force\n"
                 "  move the particles to the side the wall's normal points to\n");
}

TEST(PhysicsLimits, OverlappingPlateRegionsAreRefused) {
  json c = small_case();
  c["plates"] = {{{"name", "bottom"}, {"region", {{"lower", {-1, -1, -1}}, {"upper", {1, 1, 0.0012}}}}},
                 {{"name", "top"}, {"region", {{"lower", {-1, -1, 0.001}}, {"upper", {1, 1, 1}}}}}};
  c["plates"][0]["area"] = c["plates"][1]["area"] = 1e-6;
  expect_refused(c,
                 "config error: case.json at /plates/1/region\n"
                 "  the region overlaps that of /plates/0 ('bottom')\n"
                 "  plate regions must be disjoint: a particle belongs to one plate\n");
}

TEST(PhysicsLimits, AFluidMinimumStepAboveItsMaximumIsRefused) {
  json c = small_case();
  c["run"]["fluid"] = {{"min_time_step", 1e-2}, {"max_time_step", 1e-3}};
  expect_refused(c,
                 "config error: case.json at /run/fluid/min_time_step\n"
                 "  min_time_step 0.01 s is above max_time_step 0.001 s\n"
                 "  allowed: min_time_step <= max_time_step\n");
}

TEST(PhysicsLimits, DeeplyOverlappingParticlesAreRefused) {
  // Two 1 mm spheres 0.2 mm apart overlap by 0.8 of their radii sum, past max_overlap 0.5.
  json c = hertz_case();
  c["sources"] = json::parse(R"([{"type": "list", "particles": [
      {"material": "glass", "position": [0, 0, 0], "diameter": 0.001},
      {"material": "glass", "position": [0.0002, 0, 0], "diameter": 0.001}]}])");
  expect_refused(c,
                 "config error: case.json at /sources\n"
                 "  particle 0 and particle 1 overlap by 0.8 of their radii sum (0.0008 m) at the start, more than "
                 "/run/check/max_overlap = 0.5\n"
                 "  move the particles apart (the contact law would throw them out at once)\n");
}

// --- validate and run agree -------------------------------------------------------------------

// Cases that passed `validate` before and then failed in `run` (exit 5, after creating output).
TEST(ValidateAndRunAgree, ProbeAndFluidRefusalsComeBeforeAnythingIsWritten) {
  json shear = boxed_case();
  shear["plates"] = {{{"name", "top"}, {"region", {{"lower", {-1, -1, 0.001}}, {"upper", {1, 1, 1}}}}}};
  shear["probes"] = {{{"type", "shear"}, {"plate", "top"}, {"bottom", "bottom"}}};
  expect_refused(shear,
                 "config error: case.json at /probes/0/bottom\n"
                 "  there is no plate named 'bottom'\n"
                 "  one of: top\n");
  json top = shear;
  top["probes"][0] = {{"type", "shear"}, {"plate", "lid"}};
  expect_refused(top,
                 "config error: case.json at /probes/0/plate\n"
                 "  there is no plate named 'lid'\n"
                 "  one of: top\n");
}

TEST(ValidateAndRunAgree, InflowWithAPorePressureControllerIsRefusedBeforeTheRun) {
  // Refused in the solver's first advance() before: exit 5 with a fluid_audit.csv written.
  for (const char* solver : {"darcy_compressible", "vans_incompressible"}) {
    json c = boxed_case();
    c["grid"] = {{"cell_size", 0.002}, {"bottom", {{"z", 0}}}, {"top", {{"z", 0.004}}}};
    c["fluid"] = {{"type", solver}, {"base", "inflow"}, {"base_velocity", {{"type", "constant"}, {"value", 1e-3}}}};
    if (std::string(solver) == "darcy_compressible") c["fluid"]["compressibility"] = 4.5e-10;
    c["drag"] = {{"type", "gidaspow"}};
    c["controllers"] = {{{"type", "pore_pressure"}, {"pressure", {{"type", "constant"}, {"value", 100}}}}};
    SCOPED_TRACE(solver);
    expect_refused(c,
                   "config error: case.json at /fluid/base\n"
                   "  base \"inflow\" solves for the base pressure, and a controller also drives it\n"
                   "  remove the pore_pressure controller or prescribe the base pressure (base \"pressure\")\n");
  }
}

TEST(ValidateAndRunAgree, EveryRefusalOfTheListIsTheSameInBoth) {
  // One of each refusal above that comes after the schemas: validate and run give the same
  // exit code and the same message, and run writes nothing.
  std::vector<json> cases;
  json c = hertz_case();
  c["run"]["dem"]["time_step"] = 1e-4;
  cases.push_back(c);
  c = small_case();
  c["run"]["duration"] = 1e5;
  cases.push_back(c);
  c = boxed_case();
  c["sources"][0]["lower"] = {0.003, 0, 0};
  cases.push_back(c);
  c = small_case();
  c["run"]["stop"] = {{"plate", "nowhere"}, {"slip", 1e-3}};
  cases.push_back(c);
  c = small_case();
  c["writers"] = {{{"type", "fluid_profiles"}}};
  cases.push_back(c);
  c = small_case();
  c["controllers"] = {{{"type", "servo_normal_stress"}, {"plate", "top"}, {"stress", {{"type", "constant"}, {"value", 1e3}}}}};
  cases.push_back(c);
  for (std::size_t k = 0; k < cases.size(); ++k) {
    SCOPED_TRACE(cases[k].dump());
    const Refusal r = refuse(cases[k]);
    EXPECT_EQ(r.run.exit_code, 2);
    EXPECT_EQ(r.validate.exit_code, 2);
    EXPECT_THAT(r.run.err, HasSubstr("config error: case.json at /"));
    EXPECT_EQ(r.validate.err, r.run.err);
    EXPECT_FALSE(r.output_exists);
  }
}

TEST(ValidateAndRunAgree, ValidateFromACheckpointChecksTheStage) {
  TempDir dir("limits");
  json first = small_case();
  first["run"]["checkpoint"] = {{"stage_at_end", true}};
  const fs::path out = run_case(dir, "first", first);
  const std::string stage = (out / "checkpoints" / "stage.qsc").string();
  json next = small_case();
  next.erase("sources");
  dir.write("next.json", next);
  const Outcome ok = run_shell(cli() + " validate next.json --from " + stage, dir.path());
  EXPECT_EQ(ok.exit_code, 0) << ok.err;
  EXPECT_THAT(ok.out, HasSubstr("next.json is valid: 5 models, 8 particles"));
  // A stage case with sources, a bad reset, an unreadable checkpoint: refused as run refuses them.
  dir.write("sourced.json", small_case());
  for (const std::string& args : {"sourced.json --from " + stage, "next.json --from " + stage + " --reset spin",
                                 "next.json --from " + (dir.path() / "missing.qsc").string()}) {
    SCOPED_TRACE(args);
    const Outcome v = run_shell(cli() + " validate " + args, dir.path());
    const Outcome r = run_shell(cli() + " run " + args + " -o refused", dir.path());
    EXPECT_EQ(v.exit_code, 2);
    EXPECT_EQ(r.exit_code, 2);
    EXPECT_EQ(v.err, r.err);
    EXPECT_FALSE(fs::exists(dir.path() / "refused"));
  }
  const Outcome sourced = run_shell(cli() + " validate sourced.json --from " + stage, dir.path());
  EXPECT_EQ(sourced.err,
            "config error: sourced.json at /sources\n"
            "  a stage started from a checkpoint takes its particles from it\n"
            "  remove /sources, or start without --from and /run/start\n");
}

// --- blow-ups ---------------------------------------------------------------------------------

// bed_settling.json's 1000 spheres with a forced step `dt`, run for 0.05 s.
Outcome run_forced(const TempDir& dir, const std::string& name, double dt) {
  std::ifstream in(fs::path(QUICKSAND_EXAMPLES_DIR) / "bed_settling.json");
  json c = json::parse(in);
  c["run"]["duration"] = 0.05;
  c["run"]["output"]["progress"] = "none";
  c["run"]["dem"] = {{"time_step", dt}, {"allow_unstable_time_step", true}};
  dir.write(name + ".json", c);
  return run_shell(cli() + " run " + name + ".json", dir.path());
}

TEST(BlowUps, ATimeStepTenToAHundredTimesTooLargeEndsAsDiverged) {
  // The example's own step is 2.7e-6 s. At 1e-4 and 2.7e-4 s (37 and 100 times it) the run used
  // to "complete" with 1.6e10 and 2.5e13 J of kinetic energy; now the particles thrown out at
  // thousands of radii per step stop it, with the numbers.
  TempDir dir("blowup");
  for (double dt : {1e-4, 2.7e-4}) {
    const std::string name = dt == 1e-4 ? "ten" : "hundred";
    const Outcome o = run_forced(dir, name, dt);
    SCOPED_TRACE(name);
    EXPECT_EQ(o.exit_code, 3) << o.err;
    EXPECT_THAT(o.err, HasSubstr("radii in one DEM step, more than /run/check/max_travel_per_step = 1"));
    const auto resolved = json::parse(read_file(dir.path() / (name + "_output") / "resolved.json"));
    EXPECT_EQ(resolved["provenance"]["status"], "diverged");
    // No sample of the blown-up state was written: every energy row is below the bed's
    // potential energy scale (1000 m g h with h ~ 1 cm: about 3e-4 J; the last rows read 7e-5 J).
    const Csv energy(dir.path() / (name + "_output") / "energy.csv");
    for (double e : energy.column("total_J")) EXPECT_LT(e, 1e-3);
  }
}

TEST(BlowUps, ABlowUpBetweenChecksIsCaughtAtTheEndOfTheRun) {
  // Checks every 1e6 steps and no sample after t = 0: only the end-of-run check sees the state.
  // A stiff spring (omega dt = sqrt(2 k / m) dt = 390) on the floor blows up within 50 steps.
  json c = boxed_case();
  c["contact"] = {{"type", "linear_spring_dashpot"}, {"normal_stiffness", 1e7}};
  c["run"]["dem"] = {{"time_step", 1e-4}, {"allow_unstable_time_step", true}};
  c["run"]["duration"] = 0.005;
  c["run"]["check"] = {{"every_steps", 1000000}};
  c["run"]["output"]["every"] = 1;
  TempDir dir("blowup");
  dir.write("case.json", c);
  const Outcome o = run_shell(cli() + " run case.json", dir.path());
  EXPECT_EQ(o.exit_code, 3) << o.err;
  const auto resolved = json::parse(read_file(dir.path() / "case_output" / "resolved.json"));
  EXPECT_EQ(resolved["provenance"]["status"], "diverged");
}

}  // namespace
}  // namespace quicksand::test
