# Evaluation tests (owned by core/eval's author).
