#pragma once
// Exit statuses of the granet command (README, "Exit status"): 0 success, 2 bad input (options
// included), 3 internal error, 4 a numerical result that failed its check or a DEM run that blew
// up, 5 a run that stopped before equilibrium, 6 an output that could not be written.
namespace granet::apps {

enum ExitStatus : int { exit_ok = 0, exit_input = 2, exit_internal = 3, exit_numerical = 4, exit_not_converged = 5,
                        exit_io = 6 };

/// Set by a command whose outcome is not an exception (e.g. a relaxation that did not converge).
inline int& command_exit_status() {
  static int status = exit_ok;
  return status;
}

}  // namespace granet::apps
