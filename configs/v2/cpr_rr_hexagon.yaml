# The CPR+RR ablation reward (contact pressure + rotation, no release term) on
# the 40 mm hexagon lid, the paper's task (task.version 2: 10 Hz policy, the
# baseline code's cap, noise and latency, contact-only tactile;
# docs/config.md, "Task versions").
task:
  version: 2
lid:
  shape: hexagon
  radius: 0.040
reward:
  variant: cpr_rr
# The frozen tactile embedding trained on contact-only readings
# (`tac2motion tactile pretrain --config configs/v2/tac2motion_cylinder.yaml
#  --set tactile.encoder=pooled --out models/tactile_encoder_contact.pt`).
tactile:
  encoder: models/tactile_encoder_contact.pt
