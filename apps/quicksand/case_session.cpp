#include "case_session.hpp"

#include "quicksand/config/schema_check.hpp"
#include <fmt/format.h>

#include <algorithm>
#include <fstream>

#include "quicksand/errors.hpp"
#include "quicksand/io/binary_stream.hpp"
#include "quicksand/loop/checkpoint.hpp"
#include "quicksand/loop/domain_reader.hpp"
#include "quicksand/loop/run_settings.hpp"

namespace quicksand::cli {

namespace fs = std::filesystem;
using nlohmann::json;

namespace {
// Case "plugins" paths are relative to the case file; resolved.json keeps them absolute. A path
// that does not exist is a problem reported with the others; the rest are loaded.
std::vector<Diagnostic> load_case_plugins(Framework& framework, json& doc, const fs::path& file) {
  std::vector<Diagnostic> problems;
  auto& list = doc["plugins"];
  for (std::size_t i = 0; i < list.size(); ++i) {
    fs::path p = list[i].get<std::string>();
    if (p.is_relative()) p = fs::absolute(file.parent_path() / p);
    if (!fs::exists(p)) {
      problems.push_back({"/plugins/" + std::to_string(i),
                          "plugin path \"" + list[i].get<std::string>() + "\" does not exist",
                          {"looked for " + p.string(), "paths are relative to the case file"}});
      continue;
    }
    framework.load_plugins(p);
    list[i] = p.lexically_normal().string();
  }
  return problems;
}
// Whether the case's "plugins" is a list of strings, so that it can be loaded.
bool plugins_are_sound(const json& doc) {
  if (!doc.contains("plugins")) return true;
  const auto& list = doc["plugins"];
  return list.is_array() && std::all_of(list.begin(), list.end(), [](const json& p) { return p.is_string(); });
}
// Paths in model parameters ("x-path" in their schemas) are relative to the case file too.
void make_paths_absolute(ValidatedCase& validated, const Registry& registry, const fs::path& dir) {
  for (auto& m : validated.models) {
    resolve_paths(registry.find(m.family, m.type)->schema, m.params, dir.string());
    validated.resolved[json::json_pointer(m.pointer)].update(m.params);
  }
}
// What a checkpoint must agree with: the physics of the case, not its duration or outputs.
std::uint64_t case_fingerprint(const json& resolved) {
  std::string text;
  for (const char* key : {"materials", "contact", "domain", "walls", "plates"}) text += resolved[key].dump();
  if (resolved.contains("grid")) text += resolved["grid"].dump();
  for (const char* key : {"dem", "fluid", "gravity"}) text += resolved["run"][key].dump();
  return fingerprint(text);
}
}  // namespace

namespace {
// A checkpoint must be a regular file (reading /dev/zero or a FIFO would never end).
// `pointer` is where a case records it ("" for the command line, which names the file already).
std::ifstream open_checkpoint(const fs::path& file, const std::string& where, const std::string& pointer = "") {
  std::error_code ec;
  std::vector<std::string> named;
  if (!pointer.empty()) named.push_back("the checkpoint: " + file.string());
  if (fs::exists(file, ec) && !fs::is_regular_file(file, ec)) {
    named.push_back("give a checkpoints/*.qsc file of a run");
    throw ConfigError(where, {{pointer, "the checkpoint is not a regular file", named}});
  }
  std::ifstream in(file, std::ios::binary);
  if (!in) throw ConfigError(where, {{pointer, "cannot open the checkpoint", named}});
  return in;
}
}  // namespace

void restore_from(CaseSession& session, const fs::path& file) {
  std::ifstream in = open_checkpoint(file, "--restart " + file.string());
  try {
    session.loop->restore_checkpoint(in);
  } catch (const io::CheckpointError& e) {
    throw ConfigError("--restart " + file.string(), {{"", "cannot resume from this checkpoint", {e.what()}}});
  }
}

CaseSession open_case(Framework& framework, const fs::path& file, const std::vector<std::string>& set_texts,
                      const fs::path& output_dir) {
  return open_case(framework, file, set_texts, output_dir, StageOptions{});
}

namespace {
// The checkpoint's bytes, checked against the hash the case recorded, and the resets.
StageStart read_stage(const StageOptions& stage) {
  std::ifstream in = open_checkpoint(stage.checkpoint, stage.where(), stage.pointer("checkpoint"));
  StageStart s;
  s.checkpoint.assign(std::istreambuf_iterator<char>(in), {});
  check_recorded_hash(stage, s.checkpoint);
  for (const auto& r : stage.resets) {
    if (r == "rotation")
      s.reset_rotation = true;
    else if (r == "shear")
      s.reset_shear = true;
    else
      throw ConfigError("--reset " + r, {{"", fmt::format("unknown reset '{}'", r), {"allowed: rotation, shear"}}});
  }
  return s;
}

// What a refusal of the start's checkpoint says: the file, where the case records it, and why.
std::vector<std::string> checkpoint_details(const StageOptions& stage, const std::string& why) {
  if (stage.source.empty()) return {why};
  return {"the checkpoint: " + stage.checkpoint.string(), why};
}

// Reads the start into the loop, and records it in the resolved case (or that there is none).
void start_stage(CaseSession& session) {
  json& run = session.validated.resolved["run"];
  if (session.stage.empty()) {
    run.erase("start");
    return;
  }
  StageStart s = read_stage(session.stage);
  run["start"] = start_record(session.stage, content_hash(s.checkpoint));
  session.loop->start_stage_from(std::move(s));
}
}  // namespace

CaseSession check_case(Framework& framework, const fs::path& file, const std::vector<std::string>& set_texts) {
  CaseSession session;
  session.file = file;
  for (const auto& text : set_texts) session.overrides.push_back(parse_override(text));
  json doc = read_case_file(file);
  apply_overrides(doc, session.overrides);
  const std::string source = file.string();
  if (!doc.is_object()) check_case_structure(doc, source, session.overrides);
  doc.erase("provenance");  // written by quicksand into resolved.json, never read back
  std::vector<Diagnostic> plugin_problems;
  if (plugins_are_sound(doc)) {  // else the structural report says what is wrong with it
    if (!doc.contains("plugins")) doc["plugins"] = json::array();
    // The case's own plugins first: a copy it names wins over one of the same name in the
    // default folders (which is skipped with a warning).
    plugin_problems = load_case_plugins(framework, doc, file);
  }
  framework.load_default_plugins();
  // One pass: the structure, the plugin paths and every model's parameters, reported together.
  session.validated = resolve_case(doc, source, framework.registry(), framework.schemas(), session.overrides,
                                   std::move(plugin_problems), framework.searched());
  make_paths_absolute(session.validated, framework.registry(), fs::absolute(file).parent_path());
  return session;
}

CaseSession open_case(Framework& framework, const fs::path& file, const std::vector<std::string>& set_texts,
                      const fs::path& output_dir, const StageOptions& stage) {
  CaseSession session = check_case(framework, file, set_texts);
  session.stage = chosen_start(stage, recorded_start(session.validated.resolved, file));
  const std::string source = file.string();
  CaseModels models = build_models(session.validated, framework.registry(), source);
  SimulationState state;
  state.materials = MaterialTable::from_json(session.validated.resolved["materials"]);
  auto settings = RunSettings::from_json(session.validated.resolved["run"]);
  settings.case_fingerprint = case_fingerprint(session.validated.resolved);
  try {
    state.domain = read_domain(session.validated.resolved, state.materials);
    session.loop = std::make_unique<CoupledLoop>(settings, std::move(models), std::move(state),
                                                 RunContext{output_dir});
    start_stage(session);
    session.loop->prepare();
  } catch (const ParameterError& e) {
    throw ConfigError(source, {e.diagnostic()});
  } catch (const io::CheckpointError& e) {
    throw ConfigError(session.stage.where(), {{session.stage.pointer("checkpoint"), "cannot start a stage from this checkpoint",
                                               checkpoint_details(session.stage, e.what())}});
  } catch (const RunDiverged& e) {  // the first neighbour build found a non-finite particle
    const auto& st = session.stage;
    throw ConfigError(st.empty() ? source : st.where(),
                      {{st.empty() ? "/sources" : st.pointer("checkpoint"), "the initial particles cannot be used",
                        checkpoint_details(st, e.what())}});
  }
  return session;
}

void split_over_ranks(CaseSession& session) {
  try {
    session.loop->distribute();
  } catch (const ParameterError& e) {
    throw ConfigError(session.file.string(), {e.diagnostic()});
  }
}

}  // namespace quicksand::cli
