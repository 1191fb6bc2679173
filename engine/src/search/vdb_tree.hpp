// OpenVDB's sparse tree (RootNode -> 32^3 -> 16^3 -> 8^3 leaf, the standard 5-4-3 configuration) used
// header-only, with a leaf cache in place of ValueAccessor. Only src/search/vdb_*.cpp include this.
//
// Why header-only: the search needs the node classes alone, and linking libopenvdb.so (57 MB, ~80k
// exported symbols) makes ~26 MB of its symbol tables resident at start-up through the dynamic
// linker's symbol resolution, half the memory of a 50 000-sphere run. Grid/Tree (virtual I/O
// members) would pull that library in; the nodes do not, once delayed loading (out-of-core leaf
// buffers read from .vdb files, which rubble never reads) is configured off before the first
// OpenVDB header. Every OpenVDB symbol in rubble is instantiated here, so the layout is consistent.
#pragma once

#include <openvdb/version.h>
#undef OPENVDB_USE_DELAYED_LOADING
#include <openvdb/tree/InternalNode.h>
#include <openvdb/tree/LeafNode.h>
#include <openvdb/tree/RootNode.h>

#include <cstdint>
#include <limits>

namespace rubble::vdb {

using Coord = openvdb::Coord;
template <typename Value>
using Leaf = openvdb::tree::LeafNode<Value, 3>;
template <typename Value>
using Lower = openvdb::tree::InternalNode<Leaf<Value>, 4>;
template <typename Value>
using Root = openvdb::tree::RootNode<openvdb::tree::InternalNode<Lower<Value>, 5>>;

/// Read access that remembers the last leaf and the last 128^3 node: neighbouring queries, which
/// are nearly all of a stencil sweep, cost a compare and a leaf lookup. One per task.
template <typename Value>
class ConstLeafCache {
public:
    explicit ConstLeafCache(const Root<Value>& root) : root_(root) {}

    bool probe(const Coord& c, Value& value) {
        const Coord leaf_origin = c & ~int(Leaf<Value>::DIM - 1);
        if (leaf_origin != leaf_origin_) {
            leaf_origin_ = leaf_origin;
            const Coord lower_origin = c & ~int(Lower<Value>::DIM - 1);
            if (lower_origin != lower_origin_) {
                lower_origin_ = lower_origin;
                lower_ = root_.template probeConstNode<Lower<Value>>(c);
            }
            leaf_ = lower_ ? lower_->probeConstLeaf(c) : nullptr;
        }
        return leaf_ && leaf_->probeValue(c, value);
    }

private:
    static constexpr int kNone = std::numeric_limits<int>::max();
    const Root<Value>& root_;
    Coord leaf_origin_{kNone}, lower_origin_{kNone};
    const Lower<Value>* lower_ = nullptr;
    const Leaf<Value>* leaf_ = nullptr;
};

/// Write access with the same leaf cache (build is serial: one writer).
template <typename Value>
class LeafWriter {
public:
    explicit LeafWriter(Root<Value>& root) : root_(root) {}

    void setOn(const Coord& c, const Value& value) {
        const Coord leaf_origin = c & ~int(Leaf<Value>::DIM - 1);
        if (!leaf_ || leaf_origin != leaf_origin_) {
            leaf_origin_ = leaf_origin;
            leaf_ = root_.touchLeaf(c);
        }
        leaf_->setValueOn(c, value);
    }

private:
    Root<Value>& root_;
    Coord leaf_origin_;
    Leaf<Value>* leaf_ = nullptr;
};

}  // namespace rubble::vdb
