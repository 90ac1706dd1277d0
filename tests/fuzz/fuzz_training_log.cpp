// libFuzzer target: a training log (the recorder's output, tacit-casebase build's input).
// Any input either reads (bad records are skipped and reported) or is a LogError; a log
// that reads goes on through the case-base builder's log -> samples step, which either
// works or is a BuildError.

#include <cstddef>
#include <cstdint>
#include <string_view>

#include "tacit/casebase/log_samples.hpp"
#include "tacit/training/training_log.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  namespace training = tacit::training;
  training::TrainingLog log;
  try {
    log = training::parse_training_log(std::string_view(reinterpret_cast<const char*>(data), size),
                                       "fuzz.csv");
  } catch (const training::LogError&) {
    return 0;
  }
  const auto behavior = tacit::cbr::parse_behavior(log.header.behavior);
  if (!behavior) return 0;
  try {
    tacit::casebase::LogUse use;
    const auto samples = tacit::casebase::samples_from_log(log, *behavior, use);
    if (samples.size() > log.records.size()) __builtin_trap();
  } catch (const tacit::casebase::BuildError&) {
  }
  return 0;
}
