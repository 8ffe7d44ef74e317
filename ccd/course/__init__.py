"""Course tooling: one source per notebook, student and teacher versions, the handout."""
