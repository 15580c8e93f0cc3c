#pragma once
#include <filesystem>
#include <string>

#include <nlohmann/json.hpp>

#include "case_session.hpp"
#include "quicksand/framework.hpp"

namespace quicksand::cli {

/// The resolved case with its provenance: the case with every default filled in, and under
/// "provenance" the plugins (names, versions, libraries, build tags), the models and their
/// citations, the source revision, the derived time steps, the command line and the run status.
/// Running it as a case gives the same result.
nlohmann::json resolved_record(const CaseSession& session, const Framework& framework,
                               const std::string& command_line, const std::string& status);

/// Writes `record` as resolved.json of the run's outputs (whole, renamed into place).
void write_resolved(io::OutputFiles& files, const nlohmann::json& record);

/// Writes the loop's phase timing table as timing.txt of the run's outputs.
void write_timing(io::OutputFiles& files, const CoupledLoop& loop);

}  // namespace quicksand::cli
