"""API contract tests: inputs, errors, the command line, generate, decompose, verify, stubs,
the CMake package."""
