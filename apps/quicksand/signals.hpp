#pragma once
#include <string>

namespace quicksand::cli {

/// Makes SIGINT, SIGTERM and SIGHUP request a clean end (pending_signal() turns non-zero; a
/// second such signal ends the process at once, as the default action would, unless it comes
/// from the study driver named by QUICKSAND_STUDY_DRIVER (a dying multi-threaded driver can
/// deliver its PR_SET_PDEATHSIG once per thread); a signal the
/// process was started ignoring, as nohup does SIGHUP, stays ignored), and ignores
/// SIGPIPE (a closed pipe on the console makes the output quiet, not the run dead) and SIGXFSZ
/// (a file-size limit makes the write fail, which the run reports).
void install_signal_handlers();

/// The first of SIGINT, SIGTERM, SIGHUP received since install_signal_handlers(), or 0.
int pending_signal();

/// "SIGINT", "SIGTERM", "SIGHUP" (or "signal N").
std::string signal_name(int signal);

}  // namespace quicksand::cli
