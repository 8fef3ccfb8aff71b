"""Command-line front ends (argument parsing, printing, exit codes)."""
