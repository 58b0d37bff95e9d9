// The GL entry points the painter uses, looked up through the RenderTarget when drawing starts.
//
// Nothing links a GL library: the OSMesa backend opens Mesa only when a map is drawn, so that
// every other `sappo` command starts without loading Mesa and LLVM (a tenth of a second each
// time), and another backend hands over its own functions.
#pragma once

#include <GL/gl.h>

#include <string>

#include "sappo/render/target.hpp"

namespace sappo::render {

// X(return type, name without the gl prefix, parameters)
#define SAPPO_GL_FUNCTIONS(X)                                                                                    \
  X(void, BindTexture, (GLenum target, GLuint texture))                                                          \
  X(void, BlendFunc, (GLenum sfactor, GLenum dfactor))                                                           \
  X(void, Clear, (GLbitfield mask))                                                                              \
  X(void, ClearColor, (GLclampf r, GLclampf g, GLclampf b, GLclampf a))                                          \
  X(void, ClearDepth, (GLclampd depth))                                                                          \
  X(void, ClearStencil, (GLint s))                                                                               \
  X(void, Color4ub, (GLubyte r, GLubyte g, GLubyte b, GLubyte a))                                                \
  X(void, ColorMask, (GLboolean r, GLboolean g, GLboolean b, GLboolean a))                                       \
  X(void, ColorPointer, (GLint size, GLenum type, GLsizei stride, const GLvoid* pointer))                        \
  X(void, DeleteTextures, (GLsizei n, const GLuint* textures))                                                   \
  X(void, DepthFunc, (GLenum func))                                                                              \
  X(void, DepthMask, (GLboolean flag))                                                                           \
  X(void, Disable, (GLenum cap))                                                                                 \
  X(void, DisableClientState, (GLenum cap))                                                                      \
  X(void, DrawArrays, (GLenum mode, GLint first, GLsizei count))                                                 \
  X(void, Enable, (GLenum cap))                                                                                  \
  X(void, EnableClientState, (GLenum cap))                                                                       \
  X(void, Finish, ())                                                                                            \
  X(void, GenTextures, (GLsizei n, GLuint * textures))                                                           \
  X(void, GetBooleanv, (GLenum pname, GLboolean * params))                                                       \
  X(GLboolean, IsEnabled, (GLenum cap))                                                                          \
  X(void, LineWidth, (GLfloat width))                                                                            \
  X(void, LoadIdentity, ())                                                                                      \
  X(void, LoadMatrixd, (const GLdouble* m))                                                                      \
  X(void, MatrixMode, (GLenum mode))                                                                             \
  X(void, Ortho, (GLdouble l, GLdouble r, GLdouble b, GLdouble t, GLdouble n, GLdouble f))                       \
  X(void, PixelStorei, (GLenum pname, GLint param))                                                              \
  X(void, Scissor, (GLint x, GLint y, GLsizei w, GLsizei h))                                                     \
  X(void, StencilFunc, (GLenum func, GLint ref, GLuint mask))                                                    \
  X(void, StencilMask, (GLuint mask))                                                                            \
  X(void, StencilOp, (GLenum fail, GLenum zfail, GLenum zpass))                                                  \
  X(void, StencilOpSeparate, (GLenum face, GLenum sfail, GLenum dpfail, GLenum dppass))                          \
  X(void, TexCoordPointer, (GLint size, GLenum type, GLsizei stride, const GLvoid* pointer))                     \
  X(void, TexEnvi, (GLenum target, GLenum pname, GLint param))                                                   \
  X(void, TexImage2D,                                                                                            \
    (GLenum target, GLint level, GLint internal, GLsizei w, GLsizei h, GLint border, GLenum format, GLenum type, \
     const GLvoid* pixels))                                                                                      \
  X(void, TexParameteri, (GLenum target, GLenum pname, GLint param))                                             \
  X(void, VertexPointer, (GLint size, GLenum type, GLsizei stride, const GLvoid* pointer))                       \
  X(void, Viewport, (GLint x, GLint y, GLsizei w, GLsizei h))

struct GlApi {
#define SAPPO_GL_MEMBER(ret, name, params) ret(*name) params = nullptr;
  SAPPO_GL_FUNCTIONS(SAPPO_GL_MEMBER)
#undef SAPPO_GL_MEMBER

  // Every entry from the target; false naming the first one it lacks.
  bool load(const RenderTarget& target, std::string* error) {
#define SAPPO_GL_LOAD(ret, name, params)                                  \
  name = reinterpret_cast<ret(*) params>(target.gl_function("gl" #name)); \
  if (!name) {                                                            \
    *error = "the GL backend has no gl" #name;                            \
    return false;                                                         \
  }
    SAPPO_GL_FUNCTIONS(SAPPO_GL_LOAD)
#undef SAPPO_GL_LOAD
    return true;
  }
};

}  // namespace sappo::render
