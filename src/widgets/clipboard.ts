// The clipboard, the one way the page writes to it: it can be refused (no permission, an insecure
// page, an iframe without clipboard-write), so the caller is told and can show the text instead.

/** Puts `text` on the clipboard of `doc`'s window; resolves true when it got there. */
export async function writeClipboard(doc: Document, text: string): Promise<boolean> {
  const clipboard = doc.defaultView?.navigator.clipboard;
  if (!clipboard) return false;
  try {
    await clipboard.writeText(text);
    return true;
  } catch {
    return false;
  }
}
