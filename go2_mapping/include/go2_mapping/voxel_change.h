#pragma once
// One voxel whose free/occupied/unknown class changed during a scan update.
#include <cstdint>

#include <octomap/OcTreeKey.h>

namespace go2_mapping {

enum class VoxelClass : int8_t { kUnknown = -1, kFree = 0, kOccupied = 1 };

struct VoxelChange {
  octomap::OcTreeKey key;
  VoxelClass before = VoxelClass::kUnknown;
  VoxelClass after = VoxelClass::kUnknown;
};

}  // namespace go2_mapping
