# The CRR+RR ablation reward (contact release + rotation, no pressure term) on the 40 mm cylinder lid,
# the paper's simulation (task.version 3: 60 Hz policy, 1000-step episodes,
# the baseline code's cap, only the appendix's three randomizations,
# contact-only tactile; every value and its source: sim/task/versions/v3.yaml).
task:
  version: 3
lid:
  shape: cylinder
  radius: 0.040
reward:
  variant: crr_rr
# The frozen tactile embedding trained on contact-only readings
# (`tac2motion tactile pretrain --config configs/v2/tac2motion_cylinder.yaml
#  --set tactile.encoder=pooled --out models/tactile_encoder_contact.pt`).
tactile:
  encoder: models/tactile_encoder_contact.pt
