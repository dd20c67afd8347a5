"""Config-driven scan jobs: a YAML job (scene, sensors, poses or a trajectory, an output pattern,
a seed) validated into a :class:`Job`, planned into frames and run, one file per sensor and frame.

    from sensorsim.jobs import load_job, run_job
    job = load_job("configs/jobs/street_demo.yaml")
    written = run_job(job)
"""

from sensorsim.jobs.model import Job, load_job
from sensorsim.jobs.runner import Frame, plan_frames, run_job

__all__ = ["Frame", "Job", "load_job", "plan_frames", "run_job"]
