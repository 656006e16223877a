#pragma once
// Writes that never leave a half-written file under the target's name: a reader (a test
// comparing against a reference, a viewer, a script polling for output) sees the old file or
// the complete new one, never a truncated mix, even when the writer throws or the process dies.

#include <filesystem>
#include <functional>
#include <string_view>

namespace vs {

/// Creates a fresh temporary file next to `target` (same directory, so the final rename stays
/// on one file system and is atomic), calls `writeTo` with its path, flushes it to disk and
/// renames it over `target`. The temporary keeps the target's extension, e.g.
/// "dir/.out.exr.tmp-<pid>-<n>.exr", because writers such as OpenImageIO pick the file format
/// from the extension. `writeTo` may overwrite the (empty) temporary freely.
///
/// If `writeTo` or any later step throws, the temporary is removed, `target` is left as it was
/// and the exception propagates unchanged. A missing or unwritable directory throws vs::Error
/// naming the target and the OS reason, before `writeTo` is called.
///
/// Notes: the new file gets default permissions (0666 minus umask), not the old file's; a
/// symbolic link at `target` is replaced by the file, not written through; a process killed
/// mid-write can leave a hidden ".<name>.tmp-*" file behind.
void writeFileAtomically(
    const std::filesystem::path& target,
    const std::function<void(const std::filesystem::path& temporary)>& writeTo);

/// writeFileAtomically for a text (or any byte) payload, written as is.
void writeTextFileAtomically(const std::filesystem::path& target, std::string_view text);

}  // namespace vs
