// A normal map on the GPU: its texels as a float RGB texture, sampled as core/normal_map.h's
// sample_normal_map samples them (bilinear, repeat, no mipmaps), so the GPU and the CPU reference
// read the same normals.
#pragma once
#include "core/normal_map.h"
#include "render/gl.h"

#include <memory>

namespace shadelab {

class NormalMapTexture {
public:
    explicit NormalMapTexture(std::shared_ptr<const NormalMap> map);
    ~NormalMapTexture();
    NormalMapTexture(const NormalMapTexture&) = delete;
    NormalMapTexture& operator=(const NormalMapTexture&) = delete;

    const NormalMap* map() const { return map_.get(); }
    void bind(GLenum unit) const;

private:
    std::shared_ptr<const NormalMap> map_;
    GLuint texture_ = 0;
};

}  // namespace shadelab
