# raster_gl: filled in by its module's work.
