#include "lighting/shadow_query.h"

#include <algorithm>

#include "lighting/shadow_calc.h"
#include "lighting/shadow_packet.h"
#include "lighting/shadow_ray.h"

namespace rt {
namespace {

// A sample within the gap of the origin is lit, as in is_in_shadow: its lane leaves the packet.
void drop_samples_at_origin(ShadowPacket& packet) {
    int kept = 0;
    for (int lane = 0; lane < packet.count; ++lane) {
        if (!(packet.dist[lane] > 0.0)) continue;
        packet.dx[kept] = packet.dx[lane];
        packet.dy[kept] = packet.dy[lane];
        packet.dz[kept] = packet.dz[lane];
        packet.dist[kept] = packet.dist[lane];
        ++kept;
    }
    packet.count = kept;
}

// Fills the packet with the shadow segments of samples [start, end) (16 at most) and pads the
// unused lanes with finite rays that start blocked.
void fill_packet(double radius, const ShadowLut& set, const Vec3& light_pos, const DiscFrame& frame,
                 double gap, int start, int end, ShadowPacket& packet) {
    packet.count = std::min(end - start, ShadowPacket::kLanes);
    bool at_origin = false;
    for (int lane = 0; lane < packet.count; ++lane) {
        const ShadowSegment s =
            shadow_segment(packet.origin, frame.place(radius, set, light_pos, start + lane), gap);
        at_origin |= s.empty();
        packet.dx[lane] = s.direction.x;
        packet.dy[lane] = s.direction.y;
        packet.dz[lane] = s.direction.z;
        packet.dist[lane] = s.length;
    }
    if (at_origin) drop_samples_at_origin(packet);
    for (int lane = 0; lane < ShadowPacket::kLanes; ++lane) packet.blocked[lane] = lane >= packet.count;
    for (int lane = packet.count; lane < ShadowPacket::kLanes; ++lane)
        packet.dx[lane] = packet.dy[lane] = packet.dz[lane] = packet.dist[lane] = 1.0;
}

// The blocked rays of a packet, testing the occluders in turn until every ray is blocked.
int blocked_in_packet(const Accel& accel, const OccluderSpans& occluders, ShadowPacket& packet) {
    for (std::uint32_t i : occluders.planes) block_by_plane(accel.planes[i], packet);
    for (std::uint32_t pos : occluders.bounded) {
        if (packet.all_blocked()) break;
        block_by_prim(accel, accel.bounded[pos], packet);
    }
    return packet.blocked_count();
}

}  // namespace

int ShadowQuery::count_blocked_among(const Vec3& origin, double gap, std::uint32_t pixel,
                                     const OccluderSpans& occluders) const {
    if (end_ <= first_ || occluders.empty()) return 0;
    const DiscFrame frame(set_.sampler, light_pos_, origin, pixel);
    ShadowPacket packet;
    packet.origin = origin;
    int blocked = 0;
    for (int start = first_; start < end_; start += ShadowPacket::kLanes) {
        fill_packet(config_.radius, set_, light_pos_, frame, gap, start, end_, packet);
        blocked += blocked_in_packet(accel_, occluders, packet);
    }
    return blocked;
}

void ShadowQuery::find_occluders(const Vec3& origin, const PoolView* pool, Occluders& out) const {
    if (pool)
        gather_occluders_among(accel_, origin, light_pos_, config_, *pool, out);
    else
        gather_occluders(accel_, origin, light_pos_, config_, out);
}

}  // namespace rt
