"""Running the cluster: one server in this process (``serve``), all four on loopback (``launcher``), and the
container health check (``python -m anypart.cluster.healthcheck``)."""
