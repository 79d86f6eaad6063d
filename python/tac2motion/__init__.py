"""tac2motion for Python: the batched lid-twisting env (VectorEnv), the
paper's evaluation (evaluate) and trained policies (Policy), over the same
C++ libraries as the `tac2motion` command line.

    import tac2motion
    env = tac2motion.VectorEnv("configs/v2/tac2motion_cylinder.yaml", num_envs=8)
    table = tac2motion.evaluate(policy="models/tac2motion_hybrid_cylinder.pt",
                                agents=10)
    actions = tac2motion.Policy("models/tac2motion_cylinder.pt").act(obs)
"""

from ._core import Policy, __version__, controllers, evaluate, source_dir
from .spaces import Box
from .vector_env import VectorEnv

__all__ = ["Box", "Policy", "VectorEnv", "controllers", "evaluate",
           "source_dir", "__version__"]
