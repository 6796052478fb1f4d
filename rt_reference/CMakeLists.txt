# rt_reference: filled in by its module's work.
