#include "hw/hand_endpoint.h"

#include <spdlog/spdlog.h>

#include <algorithm>
#include <deque>
#include <utility>

namespace t2m::hw {
namespace {

constexpr double kStatusRate = 10;     // Hz
constexpr int kRejectionsLogged = 20;  // then only counted

msg::HandStatus StatusMessage(const HandSafety& safety, uint64_t seq,
                              const HandIdentity& identity,
                              uint64_t rejected_other_controller,
                              const std::string& controller) {
  msg::HandStatus s;
  FillHeader(s.header(), seq);
  s.mode(ToMessage(safety.mode()));
  const SafetyCounters& c = safety.counters();
  s.accepted(c.accepted);
  s.rejected_malformed(c.rejected_malformed);
  s.rejected_non_finite(c.rejected_non_finite);
  s.rejected_stale(c.rejected_stale);
  s.rejected_out_of_order(c.rejected_out_of_order);
  s.rejected_estopped(c.rejected_estopped);
  s.clamped(c.clamped);
  s.rejected_out_of_range(c.rejected_out_of_range);
  s.rate_limited(c.rate_limited);
  s.watchdog_trips(c.watchdog_trips);
  s.rejected_other_controller(rejected_other_controller);
  s.actuation(identity.actuation);
  s.joint_loop_rate(identity.joint_loop_rate);
  s.reality(identity.reality.substr(0, 64));
  s.controller(controller.substr(0, 64));
  return s;
}

}  // namespace

void FillHeader(msg::Stamp& header, uint64_t seq) {
  header.stamp_ns(NowNs());
  header.seq(seq);
}

HandEndpoint::HandEndpoint(DdsParticipant& participant,
                           const BridgeConfig& config, std::string node)
    : node_(std::move(node)),
      state_writer_(participant, kJointStateTopic, TopicKind::kStream,
                    config.hand.rate),
      status_writer_(participant, kStatusTopic, TopicKind::kLatched,
                     kStatusRate),
      commands_(participant, kJointCommandTopic, TopicKind::kCommand,
                kSlowestControllerRate),
      estops_(participant, kEStopTopic, TopicKind::kLatched, kStatusRate),
      safety_(config.hand.safety),
      status_every_(
          std::max(1, static_cast<int>(config.hand.rate / kStatusRate))),
      owner_timeout_ns_(
          static_cast<uint64_t>(config.hand.safety.watchdog_timeout * 1e9)) {
  identity_.joint_loop_rate = config.hand.rate;
  const std::vector<std::string>& names = StateJointNames();
  for (const std::string& n : names) state_.name().emplace_back(n);
  state_.position().assign(names.size(), 0.0);
  state_.velocity().assign(names.size(), 0.0);
  state_.effort().assign(names.size(), 0.0);
  state_.target().assign(names.size(), 0.0);
}

void HandEndpoint::SetLink(const LinkParams& link, double hand_rate) {
  ValidateLink(link, hand_rate);
  command_delay_ = DelayLine<std::vector<msg::JointCommand>>(
      link.CommandDelayTicks(hand_rate));
  command_drop_ = link.command_drop;
  drop_rng_.seed(link.seed);
}

void HandEndpoint::Reset(const sim::JointValues& measured) {
  safety_.Reset(measured);
  last_mode_ = safety_.mode();
  PublishStatus();
}

const sim::JointValues& HandEndpoint::Update(const sim::JointValues& measured) {
  const uint64_t now = NowNs();
  for (const msg::EStop& e : estops_.Drain()) {
    safety_.HandleEStop(e.engaged());
    spdlog::warn("{}: e-stop {} ({})", node_, e.engaged() ? "engaged" : "reset",
                 e.reason().to_string());
  }
  std::vector<msg::JointCommand> arrived;
  std::bernoulli_distribution lost(command_drop_);
  std::deque<WriterId> writers;
  std::deque<msg::JointCommand> drained = commands_.Drain(&writers);
  for (size_t i = 0; i < drained.size(); ++i) {
    msg::JointCommand& c = drained[i];
    if (i < writers.size() && !FromOwner(writers[i], now)) continue;
    if (command_drop_ > 0 && lost(drop_rng_))
      ++commands_dropped_;
    else
      arrived.push_back(std::move(c));
  }
  // Handled when the link delivers them (at once on an ideal link).
  if (const auto* due = command_delay_.Push(std::move(arrived)))
    for (const msg::JointCommand& c : *due) {
      std::string why;
      if (!safety_.HandleCommand(ToCommandInput(c), now, measured, &why) &&
          rejected_logged_++ < kRejectionsLogged)
        spdlog::warn("{}: rejected command seq {}: {}", node_, c.header().seq(),
                     why);
    }
  return safety_.Tick(now);
}

void HandEndpoint::Publish(const HandReading& r) {
  FillHeader(state_.header(), ++state_seq_);
  state_.last_command_seq(safety_.last_applied_seq());
  for (int j = 0; j < sim::kNumHandJoints; ++j) {
    state_.position()[j] = r.position[j];
    state_.velocity()[j] = r.velocity[j];
    state_.effort()[j] = r.effort[j];
    state_.target()[j] = r.target[j];
  }
  for (int w = 0; w < 2; ++w)
    state_.position()[sim::kNumHandJoints + w] = r.wrist_position[w];
  state_writer_.Write(state_);
  ++ticks_;
  if (safety_.mode() != last_mode_) {
    spdlog::info("{}: {} -> {}", node_, HandModeName(last_mode_),
                 HandModeName(safety_.mode()));
    last_mode_ = safety_.mode();
    PublishStatus();
  } else if (ticks_ % status_every_ == 0) {
    PublishStatus();
  }
}

bool HandEndpoint::FromOwner(const WriterId& writer, uint64_t now_ns) {
  const bool free = owner_ == WriterId::unknown() ||
                    now_ns > owner_last_ns_ + owner_timeout_ns_;
  if (writer == owner_ || free) {
    if (writer != owner_)
      spdlog::info("{}: controller {} drives the hand", node_,
                   WriterIdText(writer));
    owner_ = writer;
    owner_last_ns_ = now_ns;
    return true;
  }
  ++rejected_other_controller_;
  if (writer != last_refused_) {
    spdlog::warn(
        "{}: refused commands from a second controller {} while {} drives "
        "the hand (one controller per hand)",
        node_, WriterIdText(writer), WriterIdText(owner_));
    last_refused_ = writer;
  }
  return false;
}

void HandEndpoint::PublishStatus() {
  msg::HandStatus status = StatusMessage(
      safety_, ++status_seq_, identity_, rejected_other_controller_,
      owner_ == WriterId::unknown() ? std::string() : WriterIdText(owner_));
  status_writer_.Write(status);
}

}  // namespace t2m::hw
