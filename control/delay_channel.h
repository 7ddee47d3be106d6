#pragma once

#include <algorithm>
#include <concepts>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <utility>
#include <vector>

#include "control/delay_model.h"

namespace teleopsim::control {

// A message that carries its creation time, s (StateFrame, Command).
template <class Message>
concept StampedMessage = requires(const Message& m) {
  { m.stamp } -> std::convertible_to<double>;
};

// A one-way link whose receiver keeps the newest message (docs/design.md section 1.2): the
// downlink (vehicle -> operator, StateFrame) or the uplink (operator -> vehicle, Command).
// | rate   | Send: the sender's, 30 Hz on both links                                    |
// |        | Receive: the receiver's, operator 30 Hz (downlink), vehicle 1 kHz (uplink) |
// | input  | Send: a message and its send time, s (also decides outages);               |
// |        | Receive: the current time, s                                               |
// | state  | in-flight messages sorted by (arrival, send order), the current message,   |
// |        | the DelayModel's RNG streams                                               |
// | output | Receive: the arrived message with the newest stamp, nullptr before any;    |
// |        | current_transit(): its arrival - stamp, s                                  |
// Jitter reorders packets (the paper's GEV spreads p1-p99 over ~98 ms against a 33 ms period),
// so a late packet with an older stamp never replaces a newer current message. Order is total:
// newer stamp first, then later send, so ties resolve the same on every run.
template <StampedMessage Message>
class DelayChannel {
 public:
  explicit DelayChannel(DelayModel model) : model_(std::move(model)) {}

  // The message arrives at t_send + delay unless it is lost, by the loss model or by an outage
  // covering t_send. The delay and the loss are drawn even for a lost message so that enabling
  // loss or outages removes messages without shifting the draws of the others.
  void Send(const Message& m, double t_send) {
    const double delay = model_.Sample();
    const std::uint64_t sequence = next_sequence_++;
    const bool dropped = model_.Drop();
    if (dropped || model_.InOutage(t_send)) {
      return;
    }
    const double arrival = t_send + delay;
    const auto position =
        std::upper_bound(in_flight_.begin(), in_flight_.end(), arrival,
                         [](double a, const Packet& packet) { return a < packet.arrival; });
    in_flight_.insert(position, Packet{arrival, sequence, m});
  }

  // Delivers everything that has arrived by t_now and returns the current message (nullptr if
  // none yet). The pointer stays valid until the next non-const call.
  const Message* Receive(double t_now) {
    const auto pending =
        std::find_if(in_flight_.begin(), in_flight_.end(),
                     [t_now](const Packet& packet) { return packet.arrival > t_now; });
    for (auto it = in_flight_.begin(); it != pending; ++it) {
      if (!current_ || Newer(*it, *current_)) {
        current_ = std::move(*it);
      }
    }
    in_flight_.erase(in_flight_.begin(), pending);
    return current_ ? &current_->message : nullptr;
  }

  // Transit delay of the current message (arrival - stamp), s; 0 for a primed message or none.
  // Its age, now - stamp, is the paper's tau2.
  double current_transit() const {
    return current_ ? current_->arrival - static_cast<double>(current_->message.stamp) : 0.0;
  }

  // Drops everything in flight and the current message (vehicle reset).
  void Flush() {
    in_flight_.clear();
    current_.reset();
  }

  // Makes m the current message as if it had arrived at its stamp and been sent now (run start).
  void Prime(const Message& m) {
    current_ = Packet{static_cast<double>(m.stamp), next_sequence_++, m};
  }

  std::size_t in_flight() const { return in_flight_.size(); }

 private:
  struct Packet {
    double arrival;          // s
    std::uint64_t sequence;  // send order, for ties
    Message message;
  };

  static bool Newer(const Packet& a, const Packet& b) {
    if (a.message.stamp != b.message.stamp) {
      return a.message.stamp > b.message.stamp;
    }
    return a.sequence > b.sequence;
  }

  DelayModel model_;
  std::vector<Packet> in_flight_;  // sorted by arrival, then sequence
  std::optional<Packet> current_;
  std::uint64_t next_sequence_ = 0;
};

}  // namespace teleopsim::control
