# scenes fuzzer.
