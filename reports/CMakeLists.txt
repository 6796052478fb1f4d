# reports: filled in by its module's work.
