/**
 * Copying text for the user: the clipboard API when the page may use it, and otherwise a visible
 * fallback, a dialog with the text selected in a read-only box (Ctrl+C copies it) and a Close button.
 */

export class CopyDialog {
  private readonly dialog: HTMLDialogElement;
  private readonly text: HTMLTextAreaElement;
  private readonly heading: HTMLElement;

  constructor(doc: Document) {
    const d = doc.createElement('dialog');
    d.className = 'copy-dialog';
    d.dataset.testid = 'copy-dialog';
    d.setAttribute('aria-labelledby', 'copy-dialog-title');
    const h = doc.createElement('h2');
    h.id = 'copy-dialog-title';
    const p = doc.createElement('p');
    p.textContent =
      'The clipboard is not available here: the text is selected, press Ctrl+C (⌘C) to copy it.';
    const t = doc.createElement('textarea');
    t.readOnly = true;
    t.rows = 12;
    t.dataset.testid = 'copy-dialog-text';
    t.setAttribute('aria-label', 'Text to copy');
    const close = doc.createElement('button');
    close.type = 'button';
    close.textContent = 'Close';
    close.title = 'Close this box';
    close.setAttribute('aria-label', 'Close this box');
    close.dataset.testid = 'copy-dialog-close';
    close.addEventListener('click', () => d.close());
    d.append(h, p, t, close);
    doc.body.appendChild(d);
    this.dialog = d;
    this.text = t;
    this.heading = h;
  }

  /** Copies `text`; returns how: 'clipboard', or 'dialog' when it had to be shown for copying by hand. */
  async copy(text: string, what: string): Promise<'clipboard' | 'dialog'> {
    try {
      if (!navigator.clipboard) throw new Error('no clipboard API');
      await navigator.clipboard.writeText(text);
      return 'clipboard';
    } catch {
      this.heading.textContent = `Copy ${what}`;
      this.text.value = text;
      if (!this.dialog.open) this.dialog.showModal();
      this.text.focus();
      this.text.select();
      return 'dialog';
    }
  }
}
