"""naogait: walking gaits for the Nao V5 humanoid, after Fierro (2019).

Subpackages mirror the pipeline: ``model`` (robot data, MDH kinematics, MJCF/URDF),
``kinematics``, ``gait``, ``dynamics``, ``sim``, ``stability``, ``optimize``, ``export``,
``report`` and ``cli``.
"""

__version__ = "0.1.0"
