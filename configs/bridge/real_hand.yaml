# Deploying to the real Shadow Hand: commands by the driver's names with the
# coupled J0 = J1 + J2 of FF, MF, RF, LF; on the robot's network interface.
dds:
  domain_id: 42
  loopback_only: false
  shared_memory: false  # see hw/bridge_config.h: a killed peer stalls the writer
hand:
  kind: real
deploy:
  rate: 0               # Hz, the controller; 0 = the policy's own rate
