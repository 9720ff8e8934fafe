// smap demo: handing bytes or text the page made (the textured GLB, CURVES.json, a landmark file)
// to the browser as a download.
export function saveFile(data, name, type) {
    const url = URL.createObjectURL(new Blob([data], { type }));
    const a = document.createElement('a');
    a.href = url;
    a.download = name;
    a.click();
    // The download has started from the URL by the time this runs; the object URL may go.
    setTimeout(() => URL.revokeObjectURL(url), 10000);
}
