# shared_shading: filled in by its module's work.
