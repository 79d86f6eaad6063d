# 30 ms from controller to joints and back: 17 ms command, 17 ms state
# (one 60 Hz hand tick each way).
description: "30 ms latency: command 16.7 ms + state 16.7 ms (one hand tick each)"
link:
  command_latency_ms: 16.7
  state_latency_ms: 16.7
