// rl/'s part of the tactile encoder registry (sim/sensing/
// tactile_encoder_registry.h): the makers of the learned kinds, a
// pretrained autoencoder file (*.pt) and the encoder a self-describing
// policy embeds (<policy.pt>#tactile_encoder). Declared without libtorch.
#ifndef T2M_RL_TACTILE_ENCODER_FACTORY_H_
#define T2M_RL_TACTILE_ENCODER_FACTORY_H_

namespace t2m::rl {

// Installs both makers; idempotent and thread-safe. The program calls it
// once at start (apps/main.cc), as do rl/'s own entry points that load
// encoders, so sim::MakeTactileEncoder then makes every kind.
void ProvideLearnedTactileEncoders();

}  // namespace t2m::rl

#endif  // T2M_RL_TACTILE_ENCODER_FACTORY_H_
