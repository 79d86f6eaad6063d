# Silicone tips on a smooth lid: fingertip friction 0.5 (training 1.0).
description: "slippery tips: fingertip friction 0.5 (training 1.0)"
set:
  scene.fingertip_friction: 0.5
