# A congested link: states at 20 Hz, 10 % of the commands lost.
description: "slow lossy link: states at 20 Hz, 10% of commands lost"
link:
  state_rate: 20
  command_drop: 0.1
