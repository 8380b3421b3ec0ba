"use strict";
// Stand-in for skia-canvas: x_ite-node only asks it for a 2D context (text and image
// textures). Nothing is drawn headlessly, so every drawing call is a no-op and reads return
// transparent pixels of the requested size.

class ImageData {
  constructor(a, b, c) {
    if (typeof a === "number") {
      this.width = a;
      this.height = b;
      this.data = new Uint8ClampedArray(a * b * 4);
    } else {
      this.data = a;
      this.width = b;
      this.height = c ?? Math.floor(a.length / 4 / b);
    }
  }
}

function context2d(canvas) {
  const fixed = {
    canvas,
    font: "10px sans-serif",
    fillStyle: "#000",
    strokeStyle: "#000",
    globalAlpha: 1,
    lineWidth: 1,
    textAlign: "start",
    textBaseline: "alphabetic",
    measureText(text) {
      const w = String(text).length * 6;
      return { width: w, actualBoundingBoxAscent: 8, actualBoundingBoxDescent: 2,
               actualBoundingBoxLeft: 0, actualBoundingBoxRight: w,
               fontBoundingBoxAscent: 8, fontBoundingBoxDescent: 2 };
    },
    getImageData(x, y, w, h) { return new ImageData(Math.max(1, w), Math.max(1, h)); },
    createImageData(w, h) { return new ImageData(w, h); },
    createLinearGradient() { return { addColorStop() {} }; },
    createRadialGradient() { return { addColorStop() {} }; },
    createPattern() { return {}; },
    getTransform() { return { a: 1, b: 0, c: 0, d: 1, e: 0, f: 0 }; },
  };
  // Any other method (fillRect, drawImage, save, ...) is accepted and ignored.
  return new Proxy(fixed, {
    get(target, prop) {
      if (prop in target) return target[prop];
      if (typeof prop === "symbol") return undefined;
      return () => undefined;
    },
    set(target, prop, value) { target[prop] = value; return true; },
  });
}

class Canvas {
  constructor(width = 300, height = 150) {
    this.width = width;
    this.height = height;
  }
  getContext(type) { return type === "2d" ? context2d(this) : null; }
  toURLSync() { return "data:image/png;base64,"; }
  toDataURL() { return this.toURLSync(); }
  async toBuffer() { return Buffer.alloc(0); }
  toBufferSync() { return Buffer.alloc(0); }
}

class Image {
  constructor() { this.width = 0; this.height = 0; this.complete = true; this.src = ""; }
  decode() { return Promise.resolve(); }
}

async function loadImage() { return new Image(); }

class Path2D { constructor() {} }

module.exports = { Canvas, Image, ImageData, Path2D, loadImage };
