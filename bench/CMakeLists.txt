# Benchmarks (Google Benchmark / bench programs printing figures).
