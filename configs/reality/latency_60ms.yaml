# 60 ms round trip: two hand ticks each way.
description: "60 ms latency: command 33 ms + state 33 ms (two hand ticks each)"
link:
  command_latency_ms: 33.3
  state_latency_ms: 33.3
