"""Commands whose modules are larger (benchmarks, demo, simulation); imported lazily per command."""
