#include "rl/tactile_autoencoder.h"

#include <torch/torch.h>

#include <algorithm>
#include <cstdio>
#include <sstream>
#include <stdexcept>

#include "common/atomic_file.h"
#include "common/input_file.h"
#include "rl/zip_integrity.h"

namespace t2m::rl {
namespace {
constexpr int64_t kMagic = 0x7432'6D74'6165;  // "t2mtae"
}

void TactileFeatures(const sim::TactileReadings& r, float* out) {
  const size_t n = r.penetration.size();
  for (size_t i = 0; i < n; ++i) {
    out[2 * i] = static_cast<float>(r.penetration[i]);
    out[2 * i + 1] = static_cast<float>(
        std::min(r.distance[i], kTactileDistanceScale) / kTactileDistanceScale);
  }
}

TactileAutoencoderImpl::TactileAutoencoderImpl(int input_dim, int hidden,
                                               int latent)
    : input_dim_(input_dim), hidden_(hidden), latent_(latent) {
  encoder_ = register_module(
      "encoder", torch::nn::Sequential(
                     torch::nn::Linear(input_dim, hidden), torch::nn::ELU(),
                     torch::nn::Linear(hidden, latent), torch::nn::Tanh()));
  decoder_ = register_module(
      "decoder",
      torch::nn::Sequential(torch::nn::Linear(latent, hidden), torch::nn::ELU(),
                            torch::nn::Linear(hidden, input_dim)));
}

void SaveTactileAutoencoder(const std::string& path, TactileAutoencoder& model,
                            int k) {
  torch::serialize::OutputArchive archive;
  archive.write("meta", torch::tensor({kMagic, int64_t(model->input_dim()),
                                       int64_t(model->hidden()),
                                       int64_t(model->latent()), int64_t(k)},
                                      torch::kInt64));
  torch::serialize::OutputArchive weights;
  model->save(weights);
  archive.write("model", weights);
  // In memory first: libtorch's file writer cannot fail cleanly (a short
  // write under a full disk or a file-size limit ends in std::terminate).
  std::ostringstream buffer;
  archive.save_to(buffer);
  common::WriteFileAtomically(path, buffer.str());
}

namespace {

TactileAutoencoder FromArchive(torch::serialize::InputArchive& archive,
                               const std::string& path, int k) {
  torch::Tensor meta;
  if (!archive.try_read("meta", meta) || meta.numel() != 5 ||
      meta[0].item<int64_t>() != kMagic)
    throw std::runtime_error("'" + path +
                             "' is not a tac2motion tactile encoder");
  if (meta[4].item<int64_t>() != k)
    throw std::runtime_error("tactile encoder '" + path + "' was trained for " +
                             std::to_string(meta[4].item<int64_t>()) +
                             " taxels per finger, the scene has " +
                             std::to_string(k));
  TactileAutoencoder model(int(meta[1].item<int64_t>()),
                           int(meta[2].item<int64_t>()),
                           int(meta[3].item<int64_t>()));
  try {
    torch::serialize::InputArchive weights;
    archive.read("model", weights);
    model->load(weights);
  } catch (const c10::Error& e) {
    throw std::runtime_error("tactile encoder '" + path +
                             "' is incomplete: " + e.what_without_backtrace());
  }
  model->eval();
  return model;
}

}  // namespace

TactileAutoencoder LoadTactileAutoencoder(const std::string& path, int k) {
  return LoadTactileAutoencoderFromBytes(
      common::ReadInputFileOrRuntimeError(path, "tactile encoder"), path, k);
}

TactileAutoencoder LoadTactileAutoencoderFromBytes(const std::string& bytes,
                                                   const std::string& name,
                                                   int k) {
  // libtorch checks no CRC; a damaged pickle can crash its parser.
  if (const std::string error = ZipIntegrityError(bytes); !error.empty())
    throw std::runtime_error("cannot read tactile encoder '" + name +
                             "': truncated or corrupt (" + error + ")");
  torch::serialize::InputArchive archive;
  try {
    std::istringstream in(bytes);
    archive.load_from(in);
  } catch (const std::exception&) {
    throw std::runtime_error("cannot read tactile encoder '" + name +
                             "': truncated or corrupt");
  }
  return FromArchive(archive, name, k);
}

}  // namespace t2m::rl
