#pragma once
// Training logs -> CBR samples -> case-base (sec. III-D), for `tacit-casebase build`.
//
// Each log names, in its header, the objects its behaviour was trained against
// ("# bindings: object=ball"). The binding keys per behaviour (values are record objects:
// ball, nearest_teammate, nearest_opponent, own_goal, enemy_goal):
//   get_object, avoid_object: object   -> O
//   move_in_parallel:         object   -> O2 (theta_ref from the record's sideline_ref_rad)
//   defend_object:            object1  -> O1 (to defend), object2 -> O2 (the attacker)
//   go_sideline:              none     (theta_ref = sideline_ref_rad, R_Y from the pose)
// A record whose bound object is not valid in the robot's world model is skipped, and so is
// one whose own pose the robot did not yet know (position sigma above max_position_sigma_m:
// the first moments of a run, before the particle filter has converged).
//
// Inputs are rounded to 0.01 cm / deg and axes to 0.001 so the case-base reads well; that
// is far below the clustering thresholds (5 cm / deg, 0.25).

#include <cstddef>
#include <cstdint>
#include <span>
#include <stdexcept>
#include <string>
#include <vector>

#include "tacit/cbr/builder.hpp"
#include "tacit/training/training_log.hpp"

namespace tacit::casebase {

// The input is unusable (wrong behaviour, missing or unknown binding, no cases).
// what() is one line naming the file.
class BuildError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// The log objects a behaviour's inputs come from.
struct Bindings {
  const training::ObjectState training::TrainingRecord::*object1 = nullptr;
  const training::ObjectState training::TrainingRecord::*object2 = nullptr;
};

// Checks the log is for `b` and resolves its bindings. Throws BuildError.
Bindings resolve_bindings(const training::TrainingLog& log, cbr::Behavior b);

struct LogFilter {
  double max_position_sigma_m = 0.10;  // records with a vaguer own pose are skipped
  // The trainer's reaction time: a record's command answers what the robot perceived this
  // long before, so its sample takes its inputs from that earlier record of the same
  // episode (the record stamped command_lag_s earlier, to within 1 ms). 0: the record's own
  // perception. A command with no such record (an episode's first moments) is no sample;
  // nor is one whose earlier record lacks its objects or a converged pose.
  double command_lag_s = 0;
};

struct LogUse {
  std::string path;
  std::size_t records = 0;      // well-formed records read
  std::size_t used = 0;         // records that became samples
  std::size_t skipped = 0;      // bound object not valid (or pose not finite)
  std::size_t unlocalised = 0;  // own pose too uncertain (LogFilter)
  std::size_t unpaired = 0;     // no record command_lag_s before in the episode (in skipped)
  std::size_t bad_lines = 0;
  int torn_lines = 0;
  std::string provenance;  // the case-base header's line for this log
};

// The samples of one log, in log order. Each sample's id is first_record_id plus the
// record's index in the log, so with several logs a case id counts records across them in
// the order given (skipped records included): id 57 is the 57th record.
// Throws BuildError (see resolve_bindings).
std::vector<cbr::Sample> samples_from_log(const training::TrainingLog& log, cbr::Behavior b,
                                          LogUse& use, std::uint64_t first_record_id = 1,
                                          const LogFilter& filter = {});

struct BuildReport {
  cbr::CaseBase case_base;
  std::vector<LogUse> logs;
  std::size_t skipped = 0;  // over all logs
};

// Reads every log (training::LogError on a bad header), checks them all before using any,
// then filters and clusters their samples in the order given. Throws BuildError if no
// case is left.
BuildReport build_from_logs(std::span<const std::string> paths, cbr::Behavior b,
                            const cbr::BuildOptions& options, const LogFilter& filter = {});

}  // namespace tacit::casebase
