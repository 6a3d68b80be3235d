// The high-contrast palette (src/ui/theme.ts setPalette, src/ui/palette.ts): every chart colour and
// the field's colour map switch in place and back; its text colours hold 7:1 on white and its line
// colours 4.5:1; the link's palette= is read with its aliases, and a value naming none is said.
import { afterEach, describe, expect, it } from 'vitest';
import { paletteParam } from '../../src/ui/palette.ts';
import {
  COLORS,
  FIELD_OUTLINE,
  LAB_COLORS,
  LANDSCAPE_COLORS,
  LESSON_COLORS,
  SURFACE_COLORS,
  contrastRatio,
  fieldColourMap,
  palette,
  setPalette,
} from '../../src/ui/theme.ts';

afterEach(() => setPalette('standard'));

describe('setPalette', () => {
  it('switches every chart colour in place and back', () => {
    expect(palette()).toBe('standard');
    const standard = JSON.stringify([COLORS, LANDSCAPE_COLORS, LESSON_COLORS, SURFACE_COLORS, LAB_COLORS]);
    expect(COLORS.arc).toBe('#1c5bbf');
    setPalette('contrast');
    expect(palette()).toBe('contrast');
    expect(COLORS.arc).toBe('#004488');
    expect(COLORS.text).toBe('#000000');
    expect(LAB_COLORS.adjoint).toBe('#004488');
    expect(LANDSCAPE_COLORS.contourLow).toEqual([0, 0, 0]);
    expect(LESSON_COLORS.iterations[0]).toBe('#000000');
    expect(SURFACE_COLORS.edge).toBe('#000000');
    expect(FIELD_OUTLINE).toEqual({ color: '#ffffff', casing: '#000000' });
    setPalette('standard');
    expect(JSON.stringify([COLORS, LANDSCAPE_COLORS, LESSON_COLORS, SURFACE_COLORS, LAB_COLORS])).toBe(
      standard,
    );
    expect(FIELD_OUTLINE).toEqual({ color: '#22d3ee', casing: null });
  });

  it('high contrast: text at 7:1 or more on white, lines at 4.5:1 or more', () => {
    setPalette('contrast');
    for (const role of ['text', 'axis', 'start', 'target', 'highlightText', 'ghostLabel', 'pinned'] as const)
      expect(contrastRatio(COLORS[role], '#ffffff'), role).toBeGreaterThanOrEqual(7);
    for (const role of ['arc', 'velocity', 'force', 'objective', 'gradientNorm', 'chain'] as const)
      expect(contrastRatio(COLORS[role], '#ffffff'), role).toBeGreaterThanOrEqual(4.5);
    for (const [role, c] of Object.entries(LAB_COLORS))
      expect(contrastRatio(c, '#ffffff'), role).toBeGreaterThanOrEqual(4.5);
    expect(contrastRatio(LESSON_COLORS.timestep, '#ffffff')).toBe(21);
  });

  it('the field’s colour map: inferno, or cividis in high contrast, from dark to bright', () => {
    const rgb = (lut: Uint8ClampedArray, v: number): number[] => [...lut.subarray(4 * v, 4 * v + 4)];
    const inferno = fieldColourMap();
    expect(rgb(inferno, 0)).toEqual([0, 0, 4, 255]);
    expect(rgb(inferno, 255)).toEqual([252, 255, 164, 255]);
    setPalette('contrast');
    const cividis = fieldColourMap();
    expect(cividis).not.toBe(inferno);
    expect(rgb(cividis, 0)).toEqual([0, 32, 77, 255]);
    expect(rgb(cividis, 255)).toEqual([255, 233, 69, 255]);
    // Ordered by lightness (what reads in grey and to every viewer): luminance rises along the map.
    const lum = (v: number): number => {
      const [r, g, b] = rgb(cividis, v);
      return contrastRatio(`#${[r, g, b].map((x) => x!.toString(16).padStart(2, '0')).join('')}`, '#000000');
    };
    for (let v = 1; v < 256; v++) expect(lum(v)).toBeGreaterThanOrEqual(lum(v - 1));
    expect(fieldColourMap()).toBe(cividis); // made once per palette
  });
});

describe('paletteParam', () => {
  it('reads palette= from the query or after the scenario in the hash, with its aliases', () => {
    expect(paletteParam('', '')).toEqual({ palette: null, error: '' });
    expect(paletteParam('?palette=contrast', '')).toEqual({ palette: 'contrast', error: '' });
    expect(paletteParam('?palette=High-Contrast', '')).toEqual({ palette: 'contrast', error: '' });
    expect(paletteParam('', '#scenario=%7B%7D&palette=hc')).toEqual({ palette: 'contrast', error: '' });
    expect(paletteParam('?palette=standard', '#palette=contrast')).toEqual({
      palette: 'standard',
      error: '',
    });
  });

  it('says a value that names no palette, and keeps the standard one', () => {
    expect(paletteParam('?palette=neon', '')).toEqual({
      palette: null,
      error:
        "The link's palette=neon is not a palette: the standard colours are shown (palette=standard or palette=contrast).",
    });
  });
});
