/* The least a program can do with OSMesa: create a context, make it current
 * on a buffer, destroy it. Built with -fsanitize=address, LeakSanitizer
 * reports what libOSMesa itself leaks here (no cobuild code is involved), the
 * same blocks it reports under every rendering test: the reason for the
 * suppression in lsan.supp (scripts/sanitize.sh checks both). */
#include <GL/osmesa.h>
#include <stdio.h>
#include <stdlib.h>

int main(void) {
  enum { kWidth = 64, kHeight = 64 };
  OSMesaContext context = OSMesaCreateContextExt(OSMESA_RGBA, 24, 0, 0, NULL);
  if (context == NULL) {
    fprintf(stderr, "no OSMesa context\n");
    return 2;
  }
  unsigned char* buffer = malloc(kWidth * kHeight * 4);
  if (buffer == NULL || !OSMesaMakeCurrent(context, buffer, GL_UNSIGNED_BYTE, kWidth, kHeight)) {
    fprintf(stderr, "OSMesaMakeCurrent failed\n");
    return 2;
  }
  OSMesaDestroyContext(context);
  free(buffer);
  return 0;
}
