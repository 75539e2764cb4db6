#pragma once

namespace llum {

/// Keeps freed memory in the heap and marks it for huge pages, for a process that draws with
/// Mesa's software rasteriser (which allocates and frees large buffers every frame). Called
/// first thing by `llum` and `llum-student`; LLUM_NO_HEAP_TUNING=1 turns it off; nothing
/// outside glibc.
void tuneHeap();

} // namespace llum
