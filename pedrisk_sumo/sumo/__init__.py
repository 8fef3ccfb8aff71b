"""The SUMO adapter: builds the street net, runs SUMO through libsumo or traci,
reads it into snapshots and applies decisions. The only package that imports
SUMO's Python modules (and only lazily, inside functions)."""
