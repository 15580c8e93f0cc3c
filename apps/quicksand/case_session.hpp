#pragma once
#include <filesystem>
#include <string>
#include <vector>

#include "quicksand/config/case_validator.hpp"
#include "quicksand/framework.hpp"
#include "quicksand/loop/case_models.hpp"
#include "quicksand/loop/coupled_loop.hpp"
#include "stage_start.hpp"

namespace quicksand::cli {

/// A case read, overridden, validated against the loaded plugins, and built into a loop whose
/// particles are inserted and time steps chosen. Nothing has been written.
struct CaseSession {
  std::filesystem::path file;       ///< the case file
  std::vector<Override> overrides;  ///< from --set
  ValidatedCase validated;          ///< resolved case and model selections
  StageOptions stage;               ///< the checkpoint the loop started from (empty: the sources)
  std::unique_ptr<CoupledLoop> loop;
};

/// Reads `file`, applies the `--set` texts, loads the default plugins and the case's own into
/// `framework`, validates, builds the models and prepares the loop for `output_dir`.
/// Throws ConfigError (bad case, nothing written) or PluginError.
CaseSession open_case(Framework& framework, const std::filesystem::path& file,
                      const std::vector<std::string>& set_texts,
                      const std::filesystem::path& output_dir);

/// The first part of open_case(): reads `file`, applies the `--set` texts, loads the plugins and
/// validates (session.loop stays empty: no particles inserted, nothing built). Throws ConfigError.
CaseSession check_case(Framework& framework, const std::filesystem::path& file,
                       const std::vector<std::string>& set_texts);

/// As open_case(), the loop taking its particles, plates and contact history from a checkpoint:
/// `stage`'s (the command line's --from) when it has one, else the one the case records under
/// /run/start. The resolved case then records that start (absolute path, content hash, resets)
/// under /run/start. Throws ConfigError for an unreadable checkpoint, an unknown reset, or a
/// checkpoint whose content no longer matches the hash the case recorded.
CaseSession open_case(Framework& framework, const std::filesystem::path& file,
                      const std::vector<std::string>& set_texts, const std::filesystem::path& output_dir,
                      const StageOptions& stage);

/// Over MPI ranks, splits the prepared (or restored) particles into the ranks' bricks; throws
/// ConfigError naming /run/decomposition for a split the case cannot take (nothing written). A
/// single process: nothing.
void split_over_ranks(CaseSession& session);

/// Replaces the session's prepared state by the checkpoint `file`'s; throws ConfigError (naming
/// the file) when it cannot be read or belongs to another case.
void restore_from(CaseSession& session, const std::filesystem::path& file);

}  // namespace quicksand::cli
