// An image with SPECTRAST_FLASH_BYTES of constants and SPECTRAST_RAM_BYTES of zeroed RAM, the
// sizes of a large scene's baked image (2.5 MB of code and tables, 3.3 MB of arena): it must boot,
// find its bss zeroed and its constants intact, and exit 0. An image past the regions' 4 MiB must
// not link (run_memory.sh checks ld's message).
#include <cstdint>
#include <cstdio>

namespace {

// Flash: a table whose first bytes are known (the rest zero); code and the vector table after a
// faulty load would be zeros too, and the image would not get here.
[[gnu::used]] const uint8_t kTables[SPECTRAST_FLASH_BYTES] = {0x5a, 0xa5, 0x3c, 0xc3};
uint8_t g_arena[SPECTRAST_RAM_BYTES];

}  // namespace

int main() {
  uint32_t bad = 0;
  for (uint32_t i = 0; i < SPECTRAST_RAM_BYTES; i += 4096) bad += g_arena[i] != 0;
  const uint8_t want[4] = {0x5a, 0xa5, 0x3c, 0xc3};
  for (int i = 0; i < 4; ++i) bad += kTables[i] != want[i];
  for (uint32_t i = 4; i < SPECTRAST_FLASH_BYTES; i += 4093) bad += kTables[i] != 0;
  g_arena[SPECTRAST_RAM_BYTES - 1] = 1;
  std::printf("memory image: %u bytes of constants, %u of bss: %s\n",
              unsigned(SPECTRAST_FLASH_BYTES), unsigned(SPECTRAST_RAM_BYTES),
              bad == 0 ? "intact" : "CORRUPT");
  return bad == 0 ? 0 : 1;
}
