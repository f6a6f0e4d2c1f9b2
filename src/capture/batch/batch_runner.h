// `vkphong capture` with --frames, --sweep or --params: every frame of the batch (or of
// this process's shard) rendered by one instance, device and pipeline (docs/cli.md,
// "Additions"; docs/batch.md). The device renders frame N+1 while frame N is read back
// and its PNG encoded and written on worker threads.
#pragma once

#include "capture/capture.h"

namespace vkphong::capture {

// 0 when every frame of the shard is written; 130 after SIGINT/SIGTERM (the frames
// already rendered are finished and listed; no partial file is left).
int runBatchCapture(const CaptureOptions& options);

}  // namespace vkphong::capture
