// DOM helpers shared by the run report (main.js) and the campaign report (campaign.js).

export function element(tag, attributes = {}, children = []) {
  const node = document.createElement(tag);
  for (const [key, value] of Object.entries(attributes)) {
    if (key === 'text') node.textContent = value;
    else node.setAttribute(key, value);
  }
  for (const child of children) node.appendChild(child);
  return node;
}

export function addStyle(css) {
  document.head.appendChild(element('style', { text: css }));
}

// A table of text cells; null cells stay empty.
export function table(columns, rows, attributes = {}) {
  const head = element('tr', {}, columns.map((c) => element('th', { text: c })));
  const body = rows.map((row) =>
    element('tr', {}, row.map((cell) => element('td', { text: cell === null ? '' : String(cell) }))),
  );
  return element('table', attributes, [element('thead', {}, [head]), element('tbody', {}, body)]);
}

// Runs a page's main; an error is kept in state.error for the browser tests and shown on the page.
export function runPage(main, state, prefix) {
  try {
    main();
  } catch (error) {
    state.error = String(error && error.stack ? error.stack : error);
    console.error(prefix, error);
    const app = document.getElementById('app');
    if (app) app.appendChild(element('pre', { class: 'status failed', text: state.error }));
  }
}
