#include "rl/checkpoint.h"

#include <torch/serialize.h>

#include <cmath>
#include <cstring>
#include <sstream>
#include <stdexcept>

#include "common/atomic_file.h"
#include "common/input_file.h"
#include "rl/checkpoint_header.h"
#include "rl/zip_integrity.h"

namespace t2m::rl {
namespace {

torch::Tensor ToTensor(const std::vector<double>& v) {
  return torch::tensor(v, torch::kFloat64);
}
std::vector<double> FromTensor(const torch::Tensor& t) {
  const auto c = t.contiguous().to(torch::kFloat64);
  return std::vector<double>(c.data_ptr<double>(),
                             c.data_ptr<double>() + c.numel());
}

// FNV-1a over the bytes of every weight and normalizer value: a flipped
// byte anywhere in them changes it (the archive's own CRCs are not checked
// when libtorch loads).
int64_t Digest(ActorCritic& model, const Normalizers& norms) {
  uint64_t h = 1469598103934665603ull;
  auto mix = [&h](const void* data, size_t bytes) {
    const auto* p = static_cast<const unsigned char*>(data);
    for (size_t i = 0; i < bytes; ++i) h = (h ^ p[i]) * 1099511628211ull;
  };
  for (const auto& t : model->parameters()) {
    const auto c = t.detach().contiguous().to(torch::kFloat32);
    mix(c.data_ptr<float>(), sizeof(float) * c.numel());
  }
  for (const RunningMeanStd* r : {&norms.obs, &norms.state, &norms.value}) {
    mix(r->mean().data(), sizeof(double) * r->mean().size());
    mix(r->var().data(), sizeof(double) * r->var().size());
    const double count = r->count();
    mix(&count, sizeof(count));
  }
  mix(&norms.obs_clip, sizeof(norms.obs_clip));
  return static_cast<int64_t>(h);
}

// FNV-1a over everything else that changes behaviour: the interface
// (shape header), the training progress, and the embedded config, version
// and tactile encoder (a flipped digit in the config would silently turn
// a 40 mm lid into a 30 mm one). Files written before it have none.
int64_t MetadataDigest(const torch::Tensor& shape,
                       const torch::Tensor& progress, const PolicyMetadata& m) {
  uint64_t h = 1469598103934665603ull;
  auto mix = [&h](const void* data, size_t bytes) {
    const auto* p = static_cast<const unsigned char*>(data);
    for (size_t i = 0; i < bytes; ++i) h = (h ^ p[i]) * 1099511628211ull;
  };
  for (const torch::Tensor* t : {&shape, &progress}) {
    const auto c = t->contiguous().to(torch::kFloat64);
    mix(c.data_ptr<double>(), sizeof(double) * c.numel());
  }
  for (const std::string* s :
       {&m.env_config, &m.toolkit_version, &m.encoder_bytes}) {
    const uint64_t n = s->size();  // lengths too: "ab"+"c" != "a"+"bc"
    mix(&n, sizeof(n));
    mix(s->data(), s->size());
  }
  return static_cast<int64_t>(h);
}

// Throws when the file carries a metadata digest that does not match, or
// carries a config with no digest over it (a file from before the digest:
// its config could be edited unnoticed) unless `seal` allows it.
void CheckMetadataDigest(torch::serialize::InputArchive& archive,
                         const std::string& path, const PolicyMetadata& m,
                         Seal seal) {
  torch::Tensor digest, shape, progress;
  if (!archive.try_read("meta_digest", digest)) {
    if (m.empty() || seal == Seal::kMayBeMissing) return;
    throw std::runtime_error(
        "'" + path +
        "' carries a config with no digest over it (written before "
        "policy files were sealed): check it, then `tac2motion policy "
        "reseal " +
        path + "`");
  }
  if (!archive.try_read("shape", shape) ||
      !archive.try_read("progress", progress) ||
      digest.item<int64_t>() != MetadataDigest(shape, progress, m))
    throw std::runtime_error("'" + path +
                             "' is corrupt: its embedded config, interface "
                             "or progress does not match the digest stored "
                             "with them");
}

bool NormalizersFinite(const Normalizers& norms) {
  for (const RunningMeanStd* r : {&norms.obs, &norms.state, &norms.value}) {
    for (double v : r->mean())
      if (!std::isfinite(v)) return false;
    for (double v : r->var())
      if (!std::isfinite(v)) return false;
  }
  return std::isfinite(norms.obs_clip);
}

TrainingState LoadFromArchive(torch::serialize::InputArchive& archive,
                              const std::string& path, ActorCritic& model,
                              torch::optim::Adam* optimizer, Normalizers& norms,
                              Seal seal = Seal::kRequired);

// The embedded config, version and encoder, checked against the digest.
PolicyMetadata MetadataFrom(torch::serialize::InputArchive& archive,
                            const std::string& path,
                            Seal seal = Seal::kRequired) {
  PolicyMetadata m;
  c10::IValue value;
  if (archive.try_read("t2m_env_config", value) && value.isString())
    m.env_config = value.toStringRef();
  if (archive.try_read("t2m_version", value) && value.isString())
    m.toolkit_version = value.toStringRef();
  torch::Tensor bytes;
  if (archive.try_read("t2m_tactile_encoder", bytes)) {
    bytes = bytes.contiguous();
    m.encoder_bytes.assign(
        reinterpret_cast<const char*>(bytes.data_ptr<uint8_t>()),
        static_cast<size_t>(bytes.numel()));
  }
  CheckMetadataDigest(archive, path, m, seal);
  return m;
}

// libtorch's reader checks no CRC, and a damaged pickle can crash its
// TorchScript type parser: the zip's CRCs are checked first.
torch::serialize::InputArchive ArchiveFromBytes(const std::string& bytes,
                                                const std::string& name) {
  if (const std::string error = ZipIntegrityError(bytes); !error.empty())
    throw std::runtime_error("cannot read checkpoint '" + name +
                             "': truncated or corrupt (" + error + ")");
  torch::serialize::InputArchive archive;
  try {
    std::istringstream in(bytes);
    archive.load_from(in);
  } catch (const std::exception&) {  // c10::Error, or TorchScript's parser
    throw std::runtime_error("cannot read checkpoint '" + name +
                             "': truncated or corrupt");
  }
  return archive;
}

torch::serialize::InputArchive OpenArchive(const std::string& path) {
  return ArchiveFromBytes(
      common::ReadInputFileOrRuntimeError(path, "checkpoint"), path);
}

}  // namespace

bool ParametersFinite(ActorCritic& model) {
  torch::NoGradGuard no_grad;
  for (const auto& t : model->parameters())
    if (!torch::isfinite(t).all().item<bool>()) return false;
  return true;
}

std::string SerializeCheckpoint(ActorCritic& model,
                                torch::optim::Adam* optimizer,
                                const Normalizers& norms,
                                const TrainingState& state,
                                const PolicyMetadata* metadata) {
  torch::serialize::OutputArchive archive;
  const torch::Tensor shape = EncodeShapeHeader(model->shape());
  archive.write("shape", shape);
  torch::serialize::OutputArchive model_archive;
  model->save(model_archive);
  archive.write("model", model_archive);
  if (optimizer) {
    torch::serialize::OutputArchive optimizer_archive;
    optimizer->save(optimizer_archive);
    archive.write("optimizer", optimizer_archive);
  }
  const RunningMeanStd* stats[3] = {&norms.obs, &norms.state, &norms.value};
  const char* names[3] = {"obs", "state", "value"};
  for (int i = 0; i < 3; ++i) {
    archive.write(std::string(names[i]) + "_mean", ToTensor(stats[i]->mean()));
    archive.write(std::string(names[i]) + "_var", ToTensor(stats[i]->var()));
    archive.write(std::string(names[i]) + "_count",
                  torch::tensor({stats[i]->count()}, torch::kFloat64));
  }
  archive.write("obs_clip", torch::tensor({norms.obs_clip}, torch::kFloat64));
  const torch::Tensor progress =
      torch::tensor({static_cast<double>(state.iteration),
                     static_cast<double>(state.env_steps), state.learning_rate,
                     state.episode_return, state.have_return ? 1.0 : 0.0},
                    torch::kFloat64);
  archive.write("progress", progress);
  archive.write("digest", torch::tensor({Digest(model, norms)}, torch::kInt64));
  if (metadata && !metadata->empty()) {
    archive.write("t2m_env_config", c10::IValue(metadata->env_config));
    archive.write("t2m_version", c10::IValue(metadata->toolkit_version));
    if (!metadata->encoder_bytes.empty()) {
      torch::Tensor bytes =
          torch::empty({static_cast<int64_t>(metadata->encoder_bytes.size())},
                       torch::kUInt8);
      std::memcpy(bytes.data_ptr<uint8_t>(), metadata->encoder_bytes.data(),
                  metadata->encoder_bytes.size());
      archive.write("t2m_tactile_encoder", bytes);
    }
  }
  archive.write(
      "meta_digest",
      torch::tensor({MetadataDigest(shape, progress,
                                    metadata ? *metadata : PolicyMetadata{})},
                    torch::kInt64));
  // Serialized in memory first: libtorch's file writer cannot fail cleanly
  // (a short write ends in std::terminate from its destructor).
  std::ostringstream buffer;
  archive.save_to(buffer);
  return buffer.str();
}

void SaveCheckpoint(const std::string& path, ActorCritic& model,
                    torch::optim::Adam* optimizer, const Normalizers& norms,
                    const TrainingState& state,
                    const PolicyMetadata* metadata) {
  if (!ParametersFinite(model) || !NormalizersFinite(norms))
    throw std::runtime_error("refusing to write '" + path +
                             "': the model has non-finite weights");
  const std::string bytes =
      SerializeCheckpoint(model, optimizer, norms, state, metadata);
  try {
    common::WriteFileAtomically(path, bytes);
  } catch (const std::runtime_error& e) {
    // e.g. "cannot write 'X': No space left on device (nothing replaced)"
    throw std::runtime_error(std::string(e.what()) +
                             "; the previous checkpoint is kept");
  }
}

PolicyMetadata ReadPolicyMetadata(const std::string& path) {
  auto archive = OpenArchive(path);
  return MetadataFrom(archive, path);
}

ActorCriticShape ReadCheckpointShape(const std::string& path) {
  auto archive = OpenArchive(path);
  torch::Tensor shape;
  if (!archive.try_read("shape", shape))
    throw std::runtime_error("'" + path + "' is not a tac2motion checkpoint");
  return ParseShapeHeader(shape, path);
}

bool HasOptimizerState(const std::string& path) {
  auto archive = OpenArchive(path);
  torch::serialize::InputArchive optimizer;
  return archive.try_read("optimizer", optimizer);
}

TrainingState LoadCheckpoint(const std::string& path, ActorCritic& model,
                             torch::optim::Adam* optimizer,
                             Normalizers& norms) {
  auto archive = OpenArchive(path);
  return LoadFromArchive(archive, path, model, optimizer, norms);
}

CheckpointFile ReadCheckpointFile(const std::string& path, Seal seal) {
  auto archive = OpenArchive(path);
  torch::Tensor shape_tensor;
  if (!archive.try_read("shape", shape_tensor))
    throw std::runtime_error("'" + path + "' is not a tac2motion checkpoint");
  const ActorCriticShape shape = ParseShapeHeader(shape_tensor, path);
  CheckpointFile file;
  file.model = ActorCritic(shape, 0.0);
  file.norms = {RunningMeanStd(shape.obs_dim), RunningMeanStd(shape.state_dim),
                RunningMeanStd(1)};
  file.state =
      LoadFromArchive(archive, path, file.model, nullptr, file.norms, seal);
  file.metadata = MetadataFrom(archive, path, seal);
  torch::serialize::InputArchive optimizer;
  file.has_optimizer = archive.try_read("optimizer", optimizer);
  return file;
}

TrainingState LoadCheckpointBytes(const std::string& bytes,
                                  const std::string& name, ActorCritic& model,
                                  torch::optim::Adam* optimizer,
                                  Normalizers& norms) {
  torch::serialize::InputArchive archive = ArchiveFromBytes(bytes, name);
  return LoadFromArchive(archive, name, model, optimizer, norms);
}

namespace {

TrainingState LoadFromArchive(torch::serialize::InputArchive& archive,
                              const std::string& path, ActorCritic& model,
                              torch::optim::Adam* optimizer, Normalizers& norms,
                              Seal seal) {
  torch::Tensor shape_tensor;
  if (!archive.try_read("shape", shape_tensor))
    throw std::runtime_error("'" + path + "' is not a tac2motion checkpoint");
  const ActorCriticShape stored = ParseShapeHeader(shape_tensor, path);
  MetadataFrom(archive, path, seal);  // throws on a digest mismatch
  const ActorCriticShape& want = model->shape();
  if (stored.obs_dim != want.obs_dim || stored.state_dim != want.state_dim ||
      stored.action_dim != want.action_dim ||
      stored.actor_hidden != want.actor_hidden ||
      stored.critic_hidden != want.critic_hidden)
    throw std::runtime_error(
        "checkpoint '" + path + "' does not match: it has " +
        DescribeShape(stored) + "; expected " + DescribeShape(want));
  try {
    torch::serialize::InputArchive model_archive;
    archive.read("model", model_archive);
    model->load(model_archive);
    if (optimizer) {
      torch::serialize::InputArchive optimizer_archive;
      if (!archive.try_read("optimizer", optimizer_archive))
        throw std::runtime_error(
            "'" + path +
            "' is a policy file (no optimizer state), not a training "
            "checkpoint: resume from the run's checkpoint.pt");
      optimizer->load(optimizer_archive);
    }
    RunningMeanStd* stats[3] = {&norms.obs, &norms.state, &norms.value};
    const char* names[3] = {"obs", "state", "value"};
    for (int i = 0; i < 3; ++i) {
      torch::Tensor mean, var, count;
      archive.read(std::string(names[i]) + "_mean", mean);
      archive.read(std::string(names[i]) + "_var", var);
      archive.read(std::string(names[i]) + "_count", count);
      stats[i]->Set(FromTensor(mean), FromTensor(var), FromTensor(count)[0]);
    }
    torch::Tensor clip;
    norms.obs_clip =
        archive.try_read("obs_clip", clip) ? FromTensor(clip).at(0) : 10.0;
    torch::Tensor progress;
    archive.read("progress", progress);
    const auto p = FromTensor(progress);
    if (p.size() < 3)
      throw std::runtime_error("checkpoint '" + path + "' is corrupt");
    TrainingState state{static_cast<long>(p[0]), static_cast<long>(p[1]), p[2]};
    if (p.size() >= 5) {
      state.episode_return = p[3];
      state.have_return = p[4] != 0;
    }
    if (!ParametersFinite(model) || !NormalizersFinite(norms))
      throw std::runtime_error("checkpoint '" + path +
                               "' is corrupt: it holds non-finite weights");
    torch::Tensor digest;
    if (archive.try_read("digest", digest) &&
        digest.item<int64_t>() != Digest(model, norms))
      throw std::runtime_error("checkpoint '" + path +
                               "' is corrupt: its contents do not match the "
                               "digest stored with them");
    return state;
  } catch (const c10::Error& e) {
    throw std::runtime_error(
        "checkpoint '" + path +
        "' is incomplete or corrupt: " + e.what_without_backtrace());
  }
}

}  // namespace

}  // namespace t2m::rl
