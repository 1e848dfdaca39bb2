#include "floor_scene.h"

#include "core/lab_state.h"
#include "core/mesh.h"

#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/type_ptr.hpp>
#include <stdexcept>

namespace floor_bench {

namespace {

// ShadeLab's default state: the camera at (0, 0, 3) looking at the origin with a 45 degree field
// of view, its lights (the first at (2, 2.5, 2) in the world), the material and Phong's exponent 32.
const char* const kVertexShader = R"(#version 330 core
layout(location = 0) in vec3 a_position;
layout(location = 1) in vec3 a_normal;
uniform mat4 u_view, u_projection;
out vec3 v_position, v_normal;
void main() {
    vec4 p = u_view * vec4(a_position, 1.0);
    v_position = p.xyz;
    v_normal = mat3(u_view) * a_normal;
    gl_Position = u_projection * p;
}
)";

// After "#version 330 core" and "#define LIGHTS N": the lights add up before the clamp, as in ShadeLab.
const char* const kFragmentShader = R"(
in vec3 v_position, v_normal;
uniform vec3 u_light[LIGHTS], u_light_color[LIGHTS];
out vec4 frag_color;
void main() {
    const vec3 color = vec3(0.85, 0.35, 0.25);
    vec3 n = normalize(v_normal), v = normalize(-v_position), sum = vec3(0.0);
    for (int i = 0; i < LIGHTS; ++i) {
        vec3 l = normalize(u_light[i] - v_position);
        float n_dot_l = dot(n, l);
        vec3 r = 2.0 * n_dot_l * n - l;
        float specular = n_dot_l > 0.0 ? 0.5 * pow(max(0.0, dot(r, v)), 32.0) : 0.0;
        sum += (0.1 * color + 0.7 * max(0.0, n_dot_l) * color + specular) * u_light_color[i];
    }
    frag_color = vec4(clamp(sum, 0.0, 1.0), 1.0);
}
)";

GLuint compile(GLenum stage, const std::string& source) {
    const GLuint shader = glCreateShader(stage);
    const char* text = source.c_str();
    glShaderSource(shader, 1, &text, nullptr);
    glCompileShader(shader);
    GLint ok = 0;
    glGetShaderiv(shader, GL_COMPILE_STATUS, &ok);
    if (!ok) throw std::runtime_error("the floor's shader does not compile");
    return shader;
}

bool parse_size(const char* text, glm::ivec2& size) {
    return std::sscanf(text, "%dx%d", &size.x, &size.y) == 2 && size.x > 0 && size.y > 0;
}

}  // namespace

bool parse_floor_options(int argc, char** argv, FloorOptions& options) {
    for (int i = 1; i < argc; ++i) {
        const char* value = i + 1 < argc ? argv[i + 1] : nullptr;
        const auto positive = [&](int& into) { return value && (into = std::atoi(value)) > 0; };
        bool ok = false;
        if (!std::strcmp(argv[i], "--size")) ok = value && parse_size(value, options.size);
        else if (!std::strcmp(argv[i], "--tessellation")) ok = positive(options.tessellation);
        else if (!std::strcmp(argv[i], "--samples")) ok = positive(options.samples);
        else if (!std::strcmp(argv[i], "--frames")) ok = positive(options.frames);
        else if (!std::strcmp(argv[i], "--lights"))
            ok = positive(options.lights) && options.lights <= shadelab::kMaxLights;
        else if (!std::strcmp(argv[i], "--out")) ok = value && (options.out = value, true);
        if (!ok) {
            std::fprintf(stderr,
                         "%s: bad option '%s' (accepted: --size WxH, --tessellation N, --samples N, "
                         "--frames N, --lights 1..4, --out FILE, each with its value)\n",
                         argv[0], argv[i]);
            return false;
        }
        ++i;
    }
    return true;
}

void print_renderer() {
    std::printf("gl: %s, OpenGL %s\n", reinterpret_cast<const char*>(glGetString(GL_RENDERER)),
                reinterpret_cast<const char*>(glGetString(GL_VERSION)));
}

FloorScene::FloorScene(const FloorOptions& options) : size_(options.size), samples_(options.samples) {
    program_ = glCreateProgram();
    const GLuint vertex = compile(GL_VERTEX_SHADER, kVertexShader),
                 fragment = compile(GL_FRAGMENT_SHADER, "#version 330 core\n#define LIGHTS " +
                                                            std::to_string(options.lights) + kFragmentShader);
    glAttachShader(program_, vertex);
    glAttachShader(program_, fragment);
    glLinkProgram(program_);
    glDeleteShader(vertex);
    glDeleteShader(fragment);
    glUseProgram(program_);
    const glm::mat4 view = glm::lookAt(glm::vec3(0, 0, 3), glm::vec3(0), glm::vec3(0, 1, 0));
    const glm::mat4 projection = glm::perspective(glm::radians(45.0f), float(size_.x) / float(size_.y), 0.1f, 100.0f);
    glUniformMatrix4fv(glGetUniformLocation(program_, "u_view"), 1, GL_FALSE, glm::value_ptr(view));
    glUniformMatrix4fv(glGetUniformLocation(program_, "u_projection"), 1, GL_FALSE, glm::value_ptr(projection));
    for (int i = 0; i < options.lights; ++i) {  // ShadeLab's default lights, in the world
        const shadelab::Light& light = shadelab::kDefaultLights[std::size_t(i)];
        const std::string index = "[" + std::to_string(i) + "]";
        glUniform3fv(glGetUniformLocation(program_, ("u_light" + index).c_str()), 1,
                     glm::value_ptr(glm::vec3(view * glm::vec4(light.position, 1.0f))));
        glUniform3fv(glGetUniformLocation(program_, ("u_light_color" + index).c_str()), 1, glm::value_ptr(light.color));
    }

    const shadelab::Mesh sphere = shadelab::make_sphere(options.tessellation);
    std::vector<glm::vec3> vertices;  // position, normal, position, normal, ...
    for (std::size_t i = 0; i < sphere.positions.size(); ++i) {
        vertices.push_back(sphere.positions[i]);
        vertices.push_back(sphere.normals[i]);
    }
    index_count_ = GLsizei(sphere.triangles.size() * 3);
    glGenVertexArrays(1, &vertex_array_);
    glBindVertexArray(vertex_array_);
    glGenBuffers(2, buffers_);
    glBindBuffer(GL_ARRAY_BUFFER, buffers_[0]);
    glBufferData(GL_ARRAY_BUFFER, GLsizeiptr(vertices.size() * sizeof(glm::vec3)), vertices.data(), GL_STATIC_DRAW);
    glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, buffers_[1]);
    glBufferData(GL_ELEMENT_ARRAY_BUFFER, GLsizeiptr(sphere.triangles.size() * sizeof(glm::uvec3)),
                 sphere.triangles.data(), GL_STATIC_DRAW);
    for (GLuint attribute : {0u, 1u}) {
        glEnableVertexAttribArray(attribute);
        glVertexAttribPointer(attribute, 3, GL_FLOAT, GL_FALSE, 2 * sizeof(glm::vec3),
                              reinterpret_cast<const void*>(attribute * sizeof(glm::vec3)));
    }

    if (samples_ > 1) {
        glGenRenderbuffers(2, renderbuffers_);
        glBindRenderbuffer(GL_RENDERBUFFER, renderbuffers_[0]);
        glRenderbufferStorageMultisample(GL_RENDERBUFFER, samples_, GL_RGBA8, size_.x, size_.y);
        glBindRenderbuffer(GL_RENDERBUFFER, renderbuffers_[1]);
        glRenderbufferStorageMultisample(GL_RENDERBUFFER, samples_, GL_DEPTH24_STENCIL8, size_.x, size_.y);
        glGenFramebuffers(1, &framebuffer_);
        glBindFramebuffer(GL_FRAMEBUFFER, framebuffer_);
        glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, renderbuffers_[0]);
        glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_STENCIL_ATTACHMENT, GL_RENDERBUFFER, renderbuffers_[1]);
        if (glCheckFramebufferStatus(GL_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE)
            throw std::runtime_error("the floor's multisampled framebuffer is incomplete");
    }
    glEnable(GL_DEPTH_TEST);
    glEnable(GL_CULL_FACE);
    glViewport(0, 0, size_.x, size_.y);
    glClearColor(0.1f, 0.1f, 0.12f, 1.0f);
}

FloorScene::~FloorScene() {
    glDeleteFramebuffers(1, &framebuffer_);
    glDeleteRenderbuffers(2, renderbuffers_);
    glDeleteBuffers(2, buffers_);
    glDeleteVertexArrays(1, &vertex_array_);
    glDeleteProgram(program_);
}

void FloorScene::draw() {
    glBindFramebuffer(GL_FRAMEBUFFER, framebuffer_);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glDrawElements(GL_TRIANGLES, index_count_, GL_UNSIGNED_INT, nullptr);
    if (samples_ <= 1) return;
    glBindFramebuffer(GL_READ_FRAMEBUFFER, framebuffer_);
    glBindFramebuffer(GL_DRAW_FRAMEBUFFER, 0);
    glBlitFramebuffer(0, 0, size_.x, size_.y, 0, 0, size_.x, size_.y, GL_COLOR_BUFFER_BIT, GL_NEAREST);
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
}

}  // namespace floor_bench
