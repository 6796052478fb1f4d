# scenes tests: see below.
