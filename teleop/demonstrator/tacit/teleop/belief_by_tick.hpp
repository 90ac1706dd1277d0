#pragma once
// The robot's beliefs (its training samples) by episode and tick, for a scripted trainer that
// acts on the belief in lockstep. The trainer answers the truth of tick k with the belief of
// tick k-1: the robot's sample of tick k exists only once it has the trainer's command for k,
// and its sample of k-1 races the sim's truth of k (the robot sends the sample after its
// command, the sim sends the truth once it has the command). Acting on the newest sample that
// happens to have arrived (k-1 or k-2, or none at an episode's second tick) made a seeded
// training run differ from run to run; the belief of exactly k-1 does not.
//
// DDS-free (templated on the sample type) so that the rule can be tested on its own.

#include <cstdint>
#include <iterator>
#include <map>
#include <utility>

namespace tacit::teleop {

template <class Sample>
class BeliefByTick {
 public:
  // A sample of the robot's belief at (episode, tick). Keeps only the newest few ticks of the
  // newest episode.
  void add(std::uint32_t episode, std::uint64_t tick, const Sample& s) {
    for (auto it = by_tick_.begin(); it != by_tick_.end();) {
      const bool old = it->first.first != episode || it->first.second + kKeepTicks < tick;
      it = old ? by_tick_.erase(it) : std::next(it);
    }
    by_tick_[{episode, tick}] = s;
  }

  // The belief to act on for the truth of (episode, tick): the sample of tick - 1, or null.
  const Sample* for_truth(std::uint32_t episode, std::uint64_t tick) const {
    if (tick == 0) return nullptr;
    const auto it = by_tick_.find({episode, tick - 1});
    return it == by_tick_.end() ? nullptr : &it->second;
  }

  // Whether the truth of (episode, tick) can be answered now. The robot sends a sample of every
  // tick it answers in training mode, so once the trainer has sent any training command, the
  // sample of tick - 1 will come (an episode's first tick, which the robot answers without
  // waiting for the trainer, included): wait for it. Before the trainer's first command the
  // robot is not in training mode and sends none: nothing to wait for.
  bool ready(std::uint32_t episode, std::uint64_t tick, bool trainer_has_commanded) const {
    return !trainer_has_commanded || for_truth(episode, tick) != nullptr;
  }

 private:
  static constexpr std::uint64_t kKeepTicks = 8;
  std::map<std::pair<std::uint32_t, std::uint64_t>, Sample> by_tick_;
};

}  // namespace tacit::teleop
