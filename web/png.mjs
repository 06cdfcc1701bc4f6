// Minimal PNG reader and pixel statistics for web/phone.mjs (8-bit RGB/RGBA,
// non-interlaced: what Chromium's screenshots are). Node's zlib, no dependencies.
import { inflateSync } from "node:zlib";

// Decodes a PNG buffer into { w, h, px } with px an RGB Uint8Array (3 bytes a pixel).
export function decode(buf) {
  if (buf.readUInt32BE(0) !== 0x89504e47) throw new Error("not a PNG");
  let pos = 8;
  let w, h, ctype;
  const idat = [];
  while (pos < buf.length) {
    const n = buf.readUInt32BE(pos);
    const kind = buf.toString("latin1", pos + 4, pos + 8);
    const body = buf.subarray(pos + 8, pos + 8 + n);
    pos += 12 + n;
    if (kind === "IHDR") {
      w = body.readUInt32BE(0);
      h = body.readUInt32BE(4);
      const depth = body[8];
      ctype = body[9];
      if (depth !== 8 || (ctype !== 2 && ctype !== 6) || body[12] !== 0) {
        throw new Error(`unsupported PNG (depth ${depth}, colour type ${ctype}, interlace ${body[12]})`);
      }
    } else if (kind === "IDAT") idat.push(body);
    else if (kind === "IEND") break;
  }
  const bpp = ctype === 6 ? 4 : 3;
  const raw = inflateSync(Buffer.concat(idat));
  const stride = w * bpp;
  let prev = new Uint8Array(stride);
  const px = new Uint8Array(w * h * 3);
  for (let y = 0; y < h; y++) {
    const f = raw[y * (stride + 1)];
    const line = Uint8Array.from(raw.subarray(y * (stride + 1) + 1, (y + 1) * (stride + 1)));
    for (let i = 0; i < stride; i++) {
      const a = i >= bpp ? line[i - bpp] : 0;
      const b = prev[i];
      const c = i >= bpp ? prev[i - bpp] : 0;
      let p = 0;
      if (f === 1) p = a;
      else if (f === 2) p = b;
      else if (f === 3) p = (a + b) >> 1;
      else if (f === 4) {
        const q = a + b - c;
        const pa = Math.abs(q - a), pb = Math.abs(q - b), pc = Math.abs(q - c);
        p = pa <= pb && pa <= pc ? a : pb <= pc ? b : c;
      }
      line[i] = (line[i] + p) & 255;
    }
    for (let x = 0; x < w; x++) {
      px.set(line.subarray(x * bpp, x * bpp + 3), (y * w + x) * 3);
    }
    prev = line;
  }
  return { w, h, px };
}

// The colour at (x, y) as 0xRRGGBB.
export function at(img, x, y) {
  const i = (y * img.w + x) * 3;
  return (img.px[i] << 16) | (img.px[i + 1] << 8) | img.px[i + 2];
}

// Largest channel difference of two 0xRRGGBB colours.
export function dist(a, b) {
  return Math.max(
    Math.abs(((a >> 16) & 255) - ((b >> 16) & 255)),
    Math.abs(((a >> 8) & 255) - ((b >> 8) & 255)),
    Math.abs((a & 255) - (b & 255))
  );
}

// The same test as web/pngcheck.py: distinct colours and the share of the commonest.
export function blankness(img) {
  const counts = new Map();
  for (let i = 0; i < img.w * img.h; i++) {
    const c = (img.px[3 * i] << 16) | (img.px[3 * i + 1] << 8) | img.px[3 * i + 2];
    counts.set(c, (counts.get(c) || 0) + 1);
  }
  let top = 0, colour = 0;
  for (const [c, n] of counts) if (n > top) [top, colour] = [n, c];
  return { colours: counts.size, share: top / (img.w * img.h), commonest: colour };
}

// Share of pixels in the rectangle [x0, x1) × [y0, y1) that differ (by more than 24 in a
// channel) between two images of the same size.
export function changedShare(a, b, x0, y0, x1, y1) {
  let n = 0, changed = 0;
  for (let y = y0; y < y1; y++) {
    for (let x = x0; x < x1; x++) {
      n++;
      if (dist(at(a, x, y), at(b, x, y)) > 24) changed++;
    }
  }
  return changed / Math.max(n, 1);
}
