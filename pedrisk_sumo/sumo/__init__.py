"""The SUMO adapter: builds the street net, runs SUMO through libsumo or traci,
reads it into snapshots (one reader for the street and for any net) and applies
decisions. The only package that imports SUMO's Python modules (traci's
constants and StepListener, sumolib); libsumo itself is imported when a
session starts it.
"""
