// GPU culling for one draw list (engine/render render_world.cpp). Work group b handles batch b: its
// candidates (object slots, in the CPU path's sorted order) lie in the instance ring at [first, first + count);
// those whose world box touches the view go, in the same order, to `visible` at [first, first + n), and
// command b draws n instances of the batch's mesh from there.
layout(local_size_x = 256) in;

struct TesseraBox {
    vec4 lo;
    vec4 hi;
};
layout(std430, binding = 1) readonly buffer TesseraBounds { TesseraBox tessera_bounds[]; };
layout(std430, binding = 2) readonly buffer TesseraRing { uint tessera_ring[]; };
layout(std430, binding = 3) writeonly buffer TesseraVisible { uint tessera_visible[]; };
struct TesseraCommand {
    uint count;
    uint instanceCount;
    uint firstIndex;
    int baseVertex;
    uint baseInstance;
};
layout(std430, binding = 4) writeonly buffer TesseraCommands { TesseraCommand tessera_commands[]; };

shared uint scan[256];

// The CPU's test (render_world.cpp boundsTouch): outside only when all 8 corners are beyond one clip plane.
bool touches(TesseraBox b) {
    int outside[6] = int[6](0, 0, 0, 0, 0, 0);
    for (int i = 0; i < 8; ++i) {
        vec3 p = vec3((i & 1) != 0 ? b.hi.x : b.lo.x, (i & 2) != 0 ? b.hi.y : b.lo.y, (i & 4) != 0 ? b.hi.z : b.lo.z);
        vec4 c = cullMatrix * vec4(p, 1.0);
        outside[0] += c.x < -c.w ? 1 : 0;
        outside[1] += c.x > c.w ? 1 : 0;
        outside[2] += c.y < -c.w ? 1 : 0;
        outside[3] += c.y > c.w ? 1 : 0;
        outside[4] += c.z < -c.w ? 1 : 0;
        outside[5] += c.z > c.w ? 1 : 0;
    }
    for (int k = 0; k < 6; ++k)
        if (outside[k] == 8) return false;
    return true;
}

void main() {
    uint b = gl_WorkGroupID.x;
    uint t = gl_LocalInvocationID.x;
    uint entry = uint(batchTable) + 4u * b;
    uint first = tessera_ring[entry];
    uint count = tessera_ring[entry + 1u];
    uint indexCount = tessera_ring[entry + 2u];
    bool never = (tessera_ring[entry + 3u] & 1u) != 0u;  // displaced geometry: never culled
    uint total = 0u;
    for (uint start = 0u; start < count; start += 256u) {
        uint i = start + t;
        uint slot = 0u;
        uint keep = 0u;
        if (i < count) {
            slot = tessera_ring[first + i];
            keep = (never || cullOn == 0 || touches(tessera_bounds[slot])) ? 1u : 0u;
        }
        scan[t] = keep;
        barrier();
        for (uint offset = 1u; offset < 256u; offset <<= 1u) {
            uint add = t >= offset ? scan[t - offset] : 0u;
            barrier();
            scan[t] += add;
            barrier();
        }
        if (keep == 1u) tessera_visible[first + total + scan[t] - 1u] = slot;
        total += scan[255];
        barrier();
    }
    if (t == 0u) tessera_commands[uint(firstCommand) + b] = TesseraCommand(indexCount, total, 0u, 0, first);
}
