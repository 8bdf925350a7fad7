#include "gl2_draw.hpp"

#include <GL/gl.h>

#include <cstddef>
#include <cstdint>

namespace ta::render {

void enable_vertex_offsets(ImGuiIO& io) { io.BackendFlags |= ImGuiBackendFlags_RendererHasVtxOffset; }

void draw_gl2(ImDrawData* draw_data, int width, int height) {
  glViewport(0, 0, width, height);
  glDisable(GL_SCISSOR_TEST);  // the last figure's scissor must not clip the clear
  glClearColor(1, 1, 1, 1);
  glClear(GL_COLOR_BUFFER_BIT);
  // the render state of ImGui's OpenGL2 backend: blending, no culling or depth, scissors
  glEnable(GL_BLEND);
  glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
  glDisable(GL_CULL_FACE);
  glDisable(GL_DEPTH_TEST);
  glDisable(GL_LIGHTING);
  glEnable(GL_SCISSOR_TEST);
  glEnable(GL_TEXTURE_2D);
  glEnableClientState(GL_VERTEX_ARRAY);
  glEnableClientState(GL_TEXTURE_COORD_ARRAY);
  glEnableClientState(GL_COLOR_ARRAY);
  glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE);
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  const ImVec2 pos = draw_data->DisplayPos, size = draw_data->DisplaySize;
  glOrtho(pos.x, pos.x + size.x, pos.y + size.y, pos.y, -1.0, 1.0);
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
  for (int n = 0; n < draw_data->CmdListsCount; ++n) {
    const ImDrawList* list = draw_data->CmdLists[n];
    for (const ImDrawCmd& cmd : list->CmdBuffer) {
      if (cmd.UserCallback) continue;  // figures add none
      const ImVec2 lo{cmd.ClipRect.x - pos.x, cmd.ClipRect.y - pos.y}, hi{cmd.ClipRect.z - pos.x, cmd.ClipRect.w - pos.y};
      if (hi.x <= lo.x || hi.y <= lo.y) continue;
      glScissor(static_cast<int>(lo.x), static_cast<int>(static_cast<float>(height) - hi.y), static_cast<int>(hi.x - lo.x), static_cast<int>(hi.y - lo.y));
      // the vertices of this command start at its offset: its 16-bit indices count from there
      const auto* v = reinterpret_cast<const char*>(list->VtxBuffer.Data + cmd.VtxOffset);
      glVertexPointer(2, GL_FLOAT, sizeof(ImDrawVert), v + offsetof(ImDrawVert, pos));
      glTexCoordPointer(2, GL_FLOAT, sizeof(ImDrawVert), v + offsetof(ImDrawVert, uv));
      glColorPointer(4, GL_UNSIGNED_BYTE, sizeof(ImDrawVert), v + offsetof(ImDrawVert, col));
      glBindTexture(GL_TEXTURE_2D, static_cast<GLuint>(reinterpret_cast<std::intptr_t>(cmd.GetTexID())));
      glDrawElements(GL_TRIANGLES, static_cast<GLsizei>(cmd.ElemCount), sizeof(ImDrawIdx) == 2 ? GL_UNSIGNED_SHORT : GL_UNSIGNED_INT,
                     list->IdxBuffer.Data + cmd.IdxOffset);
    }
  }
  glFinish();
}

}  // namespace ta::render
