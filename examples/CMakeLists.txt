# examples/: the project's own inputs (see README)
