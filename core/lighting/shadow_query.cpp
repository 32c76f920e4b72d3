#include "lighting/shadow_query.h"

#include <algorithm>

#include "lighting/shadow_calc.h"
#include "lighting/shadow_ray.h"
#include "lighting/shadow_ray_packet.h"

namespace rt {
namespace {

// A sample within the gap of the origin is lit, as in is_in_shadow: its lane leaves the packet.
// `lanes`, when given, receives each kept lane's sample (its lane before the move).
void drop_samples_at_origin(ShadowPacket& packet, std::uint8_t* lanes) {
    int kept = 0;
    for (int lane = 0; lane < packet.count; ++lane) {
        if (!(packet.dist[lane] > 0.0)) continue;
        packet.dx[kept] = packet.dx[lane];
        packet.dy[kept] = packet.dy[lane];
        packet.dz[kept] = packet.dz[lane];
        packet.dist[kept] = packet.dist[lane];
        if (lanes) lanes[kept] = std::uint8_t(lane);
        ++kept;
    }
    packet.count = kept;
}

// Fills the packet with the shadow segments of samples [start, end) (16 at most) and pads the
// unused lanes with finite rays that start blocked. The same arithmetic as
// shadow_segment(origin, frame.place(...), gap), in the same order (no FMA contraction: see
// CMakeLists.txt), written lane by lane over plain arrays so that the compiler turns the square
// roots and divisions into vector instructions: a penumbra's hundreds of rays spend much of their
// time here.
// With `lanes`, each lane's sample is start + lanes[lane] (identity unless samples were dropped).
[[gnu::always_inline]] inline void fill_packet(double radius, const ShadowLut& set, const Vec3& light_pos,
                                               const DiscFrame& frame, double gap, int start, int end,
                                               ShadowPacket& packet, std::uint8_t* lanes = nullptr) {
    const int count = std::min(end - start, ShadowPacket::kLanes);
    const glm::dvec2* offsets = set.offsets.data() + start;
    const Vec3 o = packet.origin, t = frame.t, b = frame.b;
    double length[ShadowPacket::kLanes];
    for (int lane = 0; lane < count; ++lane) {
        const double u = offsets[lane].x * radius, v = offsets[lane].y * radius;
        const double x = light_pos.x + t.x * u + b.x * v - o.x;
        const double y = light_pos.y + t.y * u + b.y * v - o.y;
        const double z = light_pos.z + t.z * u + b.z * v - o.z;
        length[lane] = std::sqrt(x * x + y * y + z * z);
        packet.dx[lane] = x / length[lane];
        packet.dy[lane] = y / length[lane];
        packet.dz[lane] = z / length[lane];
        packet.dist[lane] = length[lane] - gap;
    }
    packet.count = count;
    bool at_origin = false;
    for (int lane = 0; lane < count; ++lane) at_origin |= !(packet.dist[lane] > 0.0);
    if (at_origin) drop_samples_at_origin(packet, lanes);
    for (int lane = 0; lane < ShadowPacket::kLanes; ++lane) packet.blocked[lane] = lane >= packet.count;
    for (int lane = packet.count; lane < ShadowPacket::kLanes; ++lane)
        packet.dx[lane] = packet.dy[lane] = packet.dz[lane] = packet.dist[lane] = 1.0;
}

// The blocked rays of a packet, testing the occluders in turn until every ray is blocked.
[[gnu::always_inline]] inline int blocked_in_packet(const Accel& accel, const OccluderSpans& occluders,
                                                    ShadowPacket& packet) {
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

int ShadowQuery::count_blocked_strata(const Vec3& origin, double gap, std::uint32_t pixel,
                                      const OccluderSpans& occluders, std::uint16_t* strata) const {
    if (end_ <= first_ || occluders.empty()) return 0;
    const DiscFrame frame(set_.sampler, light_pos_, origin, pixel);
    ShadowPacket packet;
    packet.origin = origin;
    int blocked = 0;
    std::uint8_t lanes[ShadowPacket::kLanes];
    for (int start = first_; start < end_; start += ShadowPacket::kLanes) {
        for (int lane = 0; lane < ShadowPacket::kLanes; ++lane) lanes[lane] = std::uint8_t(lane);
        fill_packet(config_.radius, set_, light_pos_, frame, gap, start, end_, packet, lanes);
        blocked += blocked_in_packet(accel_, occluders, packet);
        for (int lane = 0; lane < packet.count; ++lane)
            strata[(start + lanes[lane]) % kStrata] += std::uint16_t(packet.blocked[lane] != 0);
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
