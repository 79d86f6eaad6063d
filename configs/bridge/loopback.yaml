# Default bridge settings (what the nodes use without --bridge).
dds:
  domain_id: 42
  loopback_only: true   # UDPv4 on 127.0.0.1 only
  shared_memory: false  # see hw/bridge_config.h: a killed peer stalls the writer
  topic_prefix: t2m
hand:
  kind: sim             # command naming: sim (22 joints) | real (J0 coupling)
  rate: 0               # Hz, hand loop and publishing; 0 = the env's joint loop (60 Hz)
  ema: 0.5              # target smoothing per hand tick
  watchdog_timeout: 0.25  # s without a command -> hold
  stale_after: 0.25     # s, older (or future) command stamps are rejected
  max_step: 0.1         # rad per hand tick
deploy:
  rate: 0               # Hz, the controller; 0 = the policy's own rate
  state_timeout: 5      # s to wait for the first hand state
