// irl live: the microphone's AudioWorklet. It copies every input block (mono: the
// first channel, at the AudioContext's rate, 16 kHz) to the page, in batches of
// about 20 ms so that the page's voice activity detector sees whole frames.
class MicCapture extends AudioWorkletProcessor {
  constructor() {
    super();
    this.batch = new Float32Array(320);
    this.filled = 0;
  }

  process(inputs) {
    const input = inputs[0];
    const channel = input && input[0];
    if (channel) {
      let offset = 0;
      while (offset < channel.length) {
        const n = Math.min(channel.length - offset, this.batch.length - this.filled);
        this.batch.set(channel.subarray(offset, offset + n), this.filled);
        this.filled += n;
        offset += n;
        if (this.filled === this.batch.length) {
          this.port.postMessage(this.batch, [this.batch.buffer]);
          this.batch = new Float32Array(320);
          this.filled = 0;
        }
      }
    }
    return true;
  }
}

registerProcessor("irl-mic-capture", MicCapture);
