# the sweep executable (filled in by the foundation work)
