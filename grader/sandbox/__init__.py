"""The trusted side of the sandbox: starting a worker, its limits and session, and proxies of its classes."""
