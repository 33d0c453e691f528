"""Python client of the dpcap service (DP capability: sweeps, scenarios, DNV-ST-0111 Level 1 and
Level 3, operability, design studies), results as polars DataFrames.

    from dpcap_client import Client
    c = Client("http://127.0.0.1:8080")
    job = c.wait(c.submit_sweep(vessel="tug-model", speeds_kn=[6, 9], directions_deg=[0, 90], duration_s=60))
    c.polar(job)

``dpcap_client.generated`` is generated from the server's OpenAPI document
(``regenerate.py``); this package's own layer is ``dpcap_client.client``.
"""

from .client import Client, Job, JobFailed, Level1, ProblemError

__all__ = ["Client", "Job", "JobFailed", "Level1", "ProblemError"]
