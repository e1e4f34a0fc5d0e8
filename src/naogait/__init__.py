"""naogait: walking gaits for the Nao humanoid (V5, V6), after Fierro (2019).

The public API (``import naogait as ng``); SI units everywhere (m, kg, s, rad, N, N m):

* gaits and plans: :func:`load` (a preset or a TOML file -> :class:`GaitSpec`),
  :class:`GaitParams`, :class:`FootstepPlan`, :class:`Footstep`, :class:`Floor`,
  :func:`plan_from_params`, :func:`generate` (-> :class:`GaitTrajectory`); planners
  :func:`plan_to` / :func:`plan_velocity` within :class:`StepLimits` (:func:`check_plan`);
* walking somewhere: :func:`walk` / :func:`walks` (:class:`WalkCommand` -> :class:`Walk`);
* robustness: :func:`robustness_report` over :class:`Perturbations` (:func:`load_perturbations`)
  -> :class:`RobustnessReport`;
* the front end every verb uses: :func:`prepare` (load, sample, feasibility check, coupled IK
  -> :class:`Prepared`), :func:`run` / :func:`run_many` (simulated, with model dynamics and
  stability -> :class:`GaitRun`);
* the layers one by one: :func:`gait_joints` (coupled 11-DOF IK -> :class:`JointTrajectory`),
  :func:`gait_dynamics` (Newton-Euler, ZMP), :func:`simulate` / :func:`simulate_batch`
  (MuJoCo -> :class:`SimResult`, settings :class:`SimConfig`), :func:`model_stability` /
  :func:`sim_stability` (delta_k*, delta_w*), :func:`thesis_optimisation` and :func:`search`
  (optimisation), :func:`export_naoqi` with :func:`check_export` (the real robot),
  :func:`compare` (the main job); the Nao V6 through LoLA: ``SimConfig(robot="nao-v6")``,
  :func:`export_lola` / :func:`export_lola_engine` (:data:`NAO_V6`, :data:`ROBOTS`);
* closed loop: :class:`ControllerConfig` (``SimConfig(controller=...)``);
* the online walk engine: :func:`engine_walk` (velocity commands or a pose, :class:`EngineParams`
  -> :class:`EngineWalk`, with per command its :class:`CommandResponse`: the steps it took to
  be walked, :func:`command_response`), :func:`engine_trials`, :func:`engine_pushes`,
  :class:`WorldPool`, :class:`EngineMotion` (the simulator's Motion), :class:`EngineRobot`
  and :func:`export_engine` (the robot; docs/engine.md);
* LIPM preview control: :func:`lipm_walk` (:class:`LipmParams` -> :class:`LipmWalk`);
* multi-objective search: :func:`pareto_search` over :data:`OBJECTIVES` (-> :class:`ParetoResult`),
  :func:`measure` (-> :class:`Metrics`, with a :class:`TrialSet`), :func:`executor`
  (local threads or Ray);
* the 3D replay: :func:`replay_data`, :func:`replay_page`;
* one robot's servos: :func:`export_excitation` (the stand script), :func:`identify` (fit a
  recording -> :class:`RobotProfile` of :class:`JointServo`), :func:`one_foot_excitation`
  and :func:`identify_loaded` (the position gains from a one-foot recording ->
  :class:`LoadedFit`), :func:`load_profile` (``SimConfig().with_profile(p)``; docs/sysid.md);
* errors: :class:`NaogaitError` and its subclasses in :mod:`naogait.errors`.

Subpackages mirror the pipeline: ``model`` (robot data, MDH kinematics, MJCF/URDF), ``gait``,
``kinematics``, ``dynamics``, ``sim``, ``stability``, ``optimize``, ``export``, ``report`` and
``cli`` (docs/architecture.md).
"""

from __future__ import annotations

from typing import Any

from naogait.version import __version__

#: The public API, the one list of its names: name -> (module, attribute). Each is imported on
#: first use, so that ``import naogait`` (and the console script's guard around it) does not
#: load MuJoCo until it is needed. No public name is also a submodule's name (tested): the
#: import system would bind the submodule over it.
_API = {
    "Floor": ("naogait.gait.floor", "Floor"),
    "Footstep": ("naogait.gait.plan", "Footstep"),
    "FootstepPlan": ("naogait.gait.plan", "FootstepPlan"),
    "GaitDynamics": ("naogait.dynamics.gait_dynamics", "GaitDynamics"),
    "GaitFileError": ("naogait.errors", "GaitFileError"),
    "GaitParams": ("naogait.gait.params", "GaitParams"),
    "GaitRun": ("naogait.pipeline", "GaitRun"),
    "GaitSpec": ("naogait.gait.io", "GaitSpec"),
    "GaitTrajectory": ("naogait.gait.trajectory", "GaitTrajectory"),
    "InfeasibleGaitError": ("naogait.errors", "InfeasibleGaitError"),
    "JointLimitError": ("naogait.errors", "JointLimitError"),
    "JointTrajectory": ("naogait.kinematics.joints", "JointTrajectory"),
    "NaogaitError": ("naogait.errors", "NaogaitError"),
    "PRESETS": ("naogait.gait.presets", "PRESETS"),
    "ParameterError": ("naogait.errors", "ParameterError"),
    "Perturbations": ("naogait.robustness.perturbations", "Perturbations"),
    "PlanError": ("naogait.errors", "PlanError"),
    "Prepared": ("naogait.pipeline", "Prepared"),
    "Recording": ("naogait.export.recordings", "Recording"),
    "RecordingError": ("naogait.errors", "RecordingError"),
    "RobustnessReport": ("naogait.robustness.report", "RobustnessReport"),
    "ScriptParams": ("naogait.export.naoqi", "ScriptParams"),
    "SimConfig": ("naogait.sim.config", "SimConfig"),
    "SimResult": ("naogait.sim.result", "SimResult"),
    "StabilityReport": ("naogait.stability.indices", "StabilityReport"),
    "Staged": ("naogait.gait.params", "Staged"),
    "StepLimits": ("naogait.gait.plan_check", "StepLimits"),
    "UnsafeTrajectoryError": ("naogait.errors", "UnsafeTrajectoryError"),
    "Walk": ("naogait.walking", "Walk"),
    "WalkCommand": ("naogait.walking", "WalkCommand"),
    "check_export": ("naogait.export.safety", "assess"),
    "check_plan": ("naogait.gait.plan_check", "check_plan"),
    "compare": ("naogait.report.main_job", "compare"),
    "export_naoqi": ("naogait.export.bundle", "export"),
    "gait_dynamics": ("naogait.dynamics.gait_dynamics", "gait_dynamics"),
    "gait_joints": ("naogait.kinematics.joints", "gait_joints"),
    "generate": ("naogait.gait.trajectory", "generate"),
    "load": ("naogait.gait.presets", "load"),
    "load_perturbations": ("naogait.robustness.perturbations", "load_perturbations"),
    "load_sim_config": ("naogait.sim.config", "load_sim_config"),
    "model_stability": ("naogait.stability.sources", "model_stability"),
    "plan_from_params": ("naogait.gait.plan", "plan_from_params"),
    "plan_to": ("naogait.gait.planners", "plan_to"),
    "plan_velocity": ("naogait.gait.planners", "plan_velocity"),
    "prepare": ("naogait.pipeline", "prepare"),
    "read_recording": ("naogait.export.recordings", "read_recording"),
    "robustness_report": ("naogait.robustness.report", "robustness"),
    "run": ("naogait.pipeline", "run"),
    "run_many": ("naogait.pipeline", "run_many"),
    "search": ("naogait.optimize.search", "search"),
    "sim_stability": ("naogait.stability.sources", "sim_stability"),
    "simulate": ("naogait.sim.playback", "simulate"),
    "simulate_batch": ("naogait.sim.playback", "simulate_batch"),
    "thesis_optimisation": ("naogait.optimize.thesis_method", "thesis_optimisation"),
    "walk": ("naogait.walking", "walk"),
    "walks": ("naogait.walking", "walks"),
    "write_comparison": ("naogait.report.main_job", "write_comparison"),
    "Comparison": ("naogait.report.main_job", "Comparison"),
    "gait_card": ("naogait.report.main_job", "gait_card"),
    "comparison_json": ("naogait.report.main_job", "comparison_json"),
    "ControllerConfig": ("naogait.control.config", "ControllerConfig"),
    "LipmParams": ("naogait.gait.lipm_params", "LipmParams"),
    "LipmWalk": ("naogait.lipm.generator", "LipmWalk"),
    "lipm_walk": ("naogait.lipm.generator", "lipm_walk"),
    "Metrics": ("naogait.optimize.measure", "Metrics"),
    "TrialSet": ("naogait.optimize.measure", "TrialSet"),
    "measure": ("naogait.optimize.measure", "measure"),
    "OBJECTIVES": ("naogait.optimize.objectives", "OBJECTIVES"),
    "pareto_search": ("naogait.optimize.pareto", "pareto_search"),
    "ParetoResult": ("naogait.optimize.pareto", "ParetoResult"),
    "executor": ("naogait.optimize.executors", "executor"),
    "replay_data": ("naogait.report.replay", "replay_data"),
    "replay_page": ("naogait.report.replay_html", "replay_page"),
    "Motion": ("naogait.sim.motion", "Motion"),
    "Sensors": ("naogait.sim.motion", "Sensors"),
    "Targets": ("naogait.sim.motion", "Targets"),
    "Playback": ("naogait.sim.motion", "Playback"),
    "Balanced": ("naogait.sim.balanced", "Balanced"),
    "StandStill": ("naogait.sim.stand", "StandStill"),
    "stand": ("naogait.sim.stand", "stand"),
    "Simulator": ("naogait.sim.simulator", "Simulator"),
    "PushBenchmark": ("naogait.pushes.result", "PushBenchmark"),
    "push_benchmark": ("naogait.pushes.benchmark", "benchmark"),
    "capturability_bounds": ("naogait.pushes.capturability", "impulse_bounds"),
    "Robot": ("naogait.model.robot", "Robot"),
    "ROBOTS": ("naogait.model.robot", "ROBOTS"),
    "SOLES": ("naogait.model.sole", "SOLES"),
    "EngineParams": ("naogait.engine.params", "EngineParams"),
    "EngineMotion": ("naogait.engine.motion", "EngineMotion"),
    "engine_walk": ("naogait.engine.run", "engine_walk"),
    "EngineWalk": ("naogait.engine.run", "EngineWalk"),
    "CommandResponse": ("naogait.engine.response", "CommandResponse"),
    "command_response": ("naogait.engine.response", "command_response"),
    "EngineRobot": ("naogait.engine.robot", "EngineRobot"),
    "export_engine": ("naogait.engine.export", "export_engine"),
    "export_lola": ("naogait.export.lola", "export_lola_gait"),
    "export_lola_engine": ("naogait.engine.export", "export_lola_engine"),
    "NAO_V6": ("naogait.model.robot", "NAO_V6"),
    "RobotProfile": ("naogait.model.profile", "RobotProfile"),
    "JointServo": ("naogait.model.profile", "JointServo"),
    "load_profile": ("naogait.model.profile", "load_profile"),
    "identify": ("naogait.sysid.fit", "identify"),
    "identify_loaded": ("naogait.sysid.loaded", "identify_loaded"),
    "LoadedFit": ("naogait.sysid.loaded", "LoadedFit"),
    "one_foot_excitation": ("naogait.sysid.one_foot", "one_foot_excitation"),
    "export_excitation": ("naogait.export.excitation", "export_excitation"),
    "engine_trials": ("naogait.engine.evaluate", "engine_trials"),
    "engine_pushes": ("naogait.engine.pushes", "engine_pushes"),
    "WorldPool": ("naogait.engine.shard", "WorldPool"),
}

#: The public names: those of :data:`_API` and the version (one list: this table).
__all__ = ["__version__", *sorted(_API)]


def __getattr__(name: str) -> Any:
    if name in _API:
        import importlib

        module, attr = _API[name]
        value = getattr(importlib.import_module(module), attr)
        globals()[name] = value
        return value
    raise AttributeError(f"module 'naogait' has no attribute {name!r}")


def __dir__() -> list[str]:
    return sorted(__all__)
