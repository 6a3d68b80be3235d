/**
 * Files the app hands to the user: a file name from a scenario's name, and a download of text made in
 * the page (CSV, JSON). Figures go through Plotly (views/figureButtons.ts).
 */

/** A file-name-safe form of a name: lower case, words joined by '-' ("Lecture example" → "lecture-example"). */
export function slug(name: string): string {
  return (
    name
      .toLowerCase()
      .replace(/[^a-z0-9]+/g, '-')
      .replace(/^-|-$/g, '') || 'scenario'
  );
}

/** Offers `text` as a file download named `name`. */
export function download(name: string, text: string, type: string): void {
  const url = URL.createObjectURL(new Blob([text], { type }));
  const a = document.createElement('a');
  a.href = url;
  a.download = name;
  document.body.appendChild(a);
  a.click();
  a.remove();
  // The click has started the download by the next task; a second is ample before the URL goes.
  setTimeout(() => URL.revokeObjectURL(url), 1000);
}
