#include "rl/distributed/rank_merge.h"

#include <torch/torch.h>

#include <cstring>

namespace t2m::rl::distributed {

std::vector<Moments> AllReduceMoments(ProcessGroup& group,
                                      const std::vector<Moments>& local) {
  size_t columns = 0;
  for (const Moments& m : local) columns += m.mean.size();
  // Pass 1: [count, count·mean...] per entry.
  torch::Tensor sums = torch::zeros({static_cast<long>(local.size() + columns)},
                                    torch::kFloat64);
  double* s = sums.data_ptr<double>();
  for (const Moments& m : local) {
    *s++ = m.count;
    for (double mean : m.mean) *s++ = m.count * mean;
  }
  group.AllReduceSum(sums, "normalizer merge");
  std::vector<Moments> global(local.size());
  s = sums.data_ptr<double>();
  for (size_t i = 0; i < local.size(); ++i) {
    global[i].count = *s++;
    for (size_t j = 0; j < local[i].mean.size(); ++j, ++s)
      global[i].mean.push_back(global[i].count > 0 ? *s / global[i].count : 0);
  }
  // Pass 2: count·(var + (mean − global mean)²), summed: the global M2.
  torch::Tensor spread =
      torch::zeros({static_cast<long>(columns)}, torch::kFloat64);
  double* p = spread.data_ptr<double>();
  for (size_t i = 0; i < local.size(); ++i)
    for (size_t j = 0; j < local[i].mean.size(); ++j) {
      const double d =
          local[i].count > 0 ? local[i].mean[j] - global[i].mean[j] : 0;
      *p++ =
          local[i].count > 0 ? local[i].count * (local[i].var[j] + d * d) : 0;
    }
  group.AllReduceSum(spread, "normalizer merge");
  p = spread.data_ptr<double>();
  for (Moments& g : global)
    for (size_t j = 0; j < g.mean.size(); ++j, ++p)
      g.var.push_back(g.count > 0 ? *p / g.count : 0);
  return global;
}

void AverageGradients(ProcessGroup& group,
                      const std::vector<torch::Tensor>& parameters,
                      std::vector<double>& scalars) {
  long size = static_cast<long>(scalars.size());
  for (const auto& p : parameters) size += p.numel();
  torch::Tensor flat = torch::empty({size}, torch::kFloat32);
  float* f = flat.data_ptr<float>();
  for (const auto& p : parameters) {
    const torch::Tensor& g = p.grad();
    if (g.defined())
      std::memcpy(f, g.contiguous().data_ptr<float>(),
                  sizeof(float) * p.numel());
    else
      std::fill(f, f + p.numel(), 0.0f);
    f += p.numel();
  }
  for (double v : scalars) *f++ = static_cast<float>(v);
  group.AllReduceSum(flat, "gradient all-reduce");
  flat.div_(group.world_size());
  f = flat.data_ptr<float>();
  torch::NoGradGuard no_grad;
  for (const auto& p : parameters) {
    torch::Tensor g = p.mutable_grad();
    if (!g.defined()) {
      g = torch::zeros_like(p);
      p.mutable_grad() = g;
    }
    std::memcpy(g.data_ptr<float>(), f, sizeof(float) * p.numel());
    f += p.numel();
  }
  for (double& v : scalars) v = *f++;
}

std::string BroadcastBytes(ProcessGroup& group, const std::string& bytes) {
  torch::Tensor size =
      torch::tensor({static_cast<int64_t>(bytes.size())}, torch::kInt64);
  group.Broadcast(size, 0, "state broadcast");
  torch::Tensor data = torch::empty({size.item<int64_t>()}, torch::kUInt8);
  if (group.rank() == 0)
    std::memcpy(data.data_ptr<uint8_t>(), bytes.data(), bytes.size());
  group.Broadcast(data, 0, "state broadcast");
  return std::string(reinterpret_cast<const char*>(data.data_ptr<uint8_t>()),
                     static_cast<size_t>(data.numel()));
}

}  // namespace t2m::rl::distributed
