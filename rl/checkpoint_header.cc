#include "rl/checkpoint_header.h"

#include <stdexcept>

namespace t2m::rl {
namespace {

constexpr int64_t kMagic = 0x7432'6D63'6B70;  // "t2mckp"
constexpr int64_t kVersion = 1;

}  // namespace

torch::Tensor EncodeShapeHeader(const ActorCriticShape& s) {
  std::vector<int64_t> v = {
      kMagic,      kVersion,     s.obs_dim,
      s.state_dim, s.action_dim, static_cast<int64_t>(s.actor_hidden.size())};
  v.insert(v.end(), s.actor_hidden.begin(), s.actor_hidden.end());
  v.push_back(static_cast<int64_t>(s.critic_hidden.size()));
  v.insert(v.end(), s.critic_hidden.begin(), s.critic_hidden.end());
  return torch::tensor(v, torch::kInt64);
}

ActorCriticShape ParseShapeHeader(const torch::Tensor& t,
                                  const std::string& path) {
  const auto c = t.contiguous();
  const int64_t* v = c.data_ptr<int64_t>();
  const int64_t n = c.numel();
  if (n < 7 || v[0] != kMagic)
    throw std::runtime_error("'" + path + "' is not a tac2motion checkpoint");
  if (v[1] != kVersion)
    throw std::runtime_error("'" + path + "' has checkpoint version " +
                             std::to_string(v[1]) + ", expected " +
                             std::to_string(kVersion));
  ActorCriticShape s;
  s.obs_dim = v[2];
  s.state_dim = v[3];
  s.action_dim = v[4];
  int64_t at = 5;
  const int64_t na = v[at++];
  for (int64_t i = 0; i < na && at < n; ++i) s.actor_hidden.push_back(v[at++]);
  const int64_t nc = at < n ? v[at++] : 0;
  for (int64_t i = 0; i < nc && at < n; ++i) s.critic_hidden.push_back(v[at++]);
  // The header decides what is allocated before anything else is read: a
  // damaged or hostile one must not ask for a giant network.
  auto sane = [](int64_t x, int64_t hi) { return x >= 1 && x <= hi; };
  bool ok = sane(v[2], 4096) && sane(v[3], 4096) && sane(v[4], 256) &&
            sane(na, 16) && sane(nc, 16) &&
            s.actor_hidden.size() == static_cast<size_t>(na) &&
            s.critic_hidden.size() == static_cast<size_t>(nc);
  for (int h : s.actor_hidden) ok = ok && sane(h, 8192);
  for (int h : s.critic_hidden) ok = ok && sane(h, 8192);
  if (!ok)
    throw std::runtime_error("checkpoint '" + path +
                             "' is corrupt: implausible network shape");
  return s;
}

std::string DescribeShape(const ActorCriticShape& s) {
  auto list = [](const std::vector<int>& h) {
    std::string out;
    for (int x : h) out += (out.empty() ? "" : ",") + std::to_string(x);
    return out;
  };
  return "obs " + std::to_string(s.obs_dim) + ", state " +
         std::to_string(s.state_dim) + ", action " +
         std::to_string(s.action_dim) + ", actor [" + list(s.actor_hidden) +
         "], critic [" + list(s.critic_hidden) + "]";
}

}  // namespace t2m::rl
