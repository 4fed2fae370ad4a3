#include "orienteer/mapmakers/io/cell_tree_stream.hpp"

#include "orienteer/mapmakers/io/cell_tree_file.hpp"

#include <atomic>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <fcntl.h>
#include <stdexcept>
#include <sys/stat.h>
#include <unistd.h>

namespace orienteer::mapmakers {

namespace {

constexpr std::size_t kBufferBytes = 1 << 20;

std::string errnoText() {
    return std::strerror(errno);
}

} // namespace

CellTreeMapStream::CellTreeMapStream(const std::string& path, const Scene& scene,
                                     const std::string& method,
                                     const std::vector<CellTree::DofRange>& dofs,
                                     const MapStats& stats, std::uint64_t nodeCount)
    : path_(path), header_(cellTreeHeader(scene, method, dofs, stats)),
      tail_(CellTree::payloadTail(stats)), expectedNodes_(nodeCount) {
    const auto slash = path.rfind('/');
    dir_ = slash == std::string::npos ? "." : path.substr(0, slash);
    if (dir_.empty()) dir_ = "/";
    const std::string head = CellTree::payloadHead(dofs, nodeCount);
    payloadBytes_ = head.size() + nodeCount * CellTree::kNodeRecordBytes + tail_.size();
#ifdef O_TMPFILE
    fd_ = ::open(dir_.c_str(), O_TMPFILE | O_RDWR | O_CLOEXEC, 0644);
#endif
    if (fd_ < 0) { // no unnamed files here (e.g. NFS): a named temporary, removed on failure
        const std::string base = slash == std::string::npos ? path : path.substr(slash + 1);
        std::string name = dir_ + "/." + base + ".tmp-XXXXXX";
        fd_ = ::mkostemp(name.data(), O_CLOEXEC);
        if (fd_ < 0) fail("cannot create a temporary file beside it: " + errnoText());
        named_ = name;
    }
    buffer_.reserve(kBufferBytes);
    const std::string text = mapFileHeaderText(header_, payloadBytes_, 0);
    buffer_ += text; // the header is not hashed; rewritten with the checksum at commit
    append(head.data(), head.size());
}

CellTreeMapStream::~CellTreeMapStream() {
    if (fd_ >= 0) ::close(fd_);
    if (!committed_ && !named_.empty()) ::unlink(named_.c_str());
}

void CellTreeMapStream::fail(const std::string& what) const {
    throw MapFileError(path_ + ": " + what);
}

void CellTreeMapStream::append(const char* bytes, std::size_t n) {
    hash_ = fnv1a64(bytes, n, hash_);
    buffer_.append(bytes, n);
    if (buffer_.size() >= kBufferBytes) flush();
}

void CellTreeMapStream::flush() {
    std::size_t written = 0;
    while (written < buffer_.size()) {
        const ssize_t n = ::write(fd_, buffer_.data() + written, buffer_.size() - written);
        if (n < 0) {
            if (errno == EINTR) continue;
            fail("cannot write map file: " + errnoText());
        }
        written += static_cast<std::size_t>(n);
    }
    buffer_.clear();
}

void CellTreeMapStream::node(const CellTree::Node& n) {
    char r[CellTree::kNodeRecordBytes];
    CellTree::putNodeRecord(r, n);
    append(r, sizeof r);
    ++nodes_;
}

void CellTreeMapStream::records(const char* bytes, std::size_t count, std::uint64_t base) {
    for (std::size_t i = 0; i < count; ++i) {
        CellTree::Node n = CellTree::nodeRecord(bytes + i * CellTree::kNodeRecordBytes);
        if (n.kind == CellTree::Kind::Split) {
            if (n.upper + base > UINT32_MAX) fail("more than 2^32 map nodes");
            n.upper += static_cast<std::uint32_t>(base);
        }
        node(n);
    }
}

void CellTreeMapStream::commit() {
    if (nodes_ != expectedNodes_)
        throw std::logic_error("CellTreeMapStream: " + std::to_string(nodes_) + " nodes written, " +
                               std::to_string(expectedNodes_) + " announced");
    append(tail_.data(), tail_.size());
    flush();
    const std::string text = mapFileHeaderText(header_, payloadBytes_, hash_);
    if (::pwrite(fd_, text.data(), text.size(), 0) != static_cast<ssize_t>(text.size()))
        fail("cannot write map file: " + errnoText());
    if (::fsync(fd_) != 0) fail("cannot flush map file: " + errnoText());
    if (named_.empty()) {
        // Name the unnamed file beside the target (a fresh name: linkat does not replace),
        // then rename it over the target as writeMapFile does.
        static std::atomic<unsigned> serial{0};
        const std::string proc = "/proc/self/fd/" + std::to_string(fd_);
        for (int attempt = 0; named_.empty(); ++attempt) {
            const std::string name = dir_ + "/." + path_.substr(path_.rfind('/') + 1) + ".tmp-" +
                                     std::to_string(::getpid()) + "-" +
                                     std::to_string(serial.fetch_add(1));
            if (::linkat(AT_FDCWD, proc.c_str(), AT_FDCWD, name.c_str(), AT_SYMLINK_FOLLOW) == 0)
                named_ = name;
            else if (errno != EEXIST || attempt > 100)
                fail("cannot name the finished map beside it: " + errnoText());
        }
    }
    if (std::rename(named_.c_str(), path_.c_str()) != 0) {
        const std::string err = errnoText();
        ::unlink(named_.c_str());
        named_.clear();
        fail("cannot move the finished map into place: " + err);
    }
    committed_ = true;
    const int dfd = ::open(dir_.c_str(), O_RDONLY | O_DIRECTORY);
    if (dfd >= 0) {
        ::fsync(dfd);
        ::close(dfd);
    }
}

} // namespace orienteer::mapmakers
