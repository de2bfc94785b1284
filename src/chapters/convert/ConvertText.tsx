import { CodeSnippetBlock } from '../../components/CodeSnippetBlock';
import { Prose } from '../../components/Prose';
import { useT } from '../../components/useT';
import { useConvertModel } from './model';

/** What the converter does and what to watch for; the rotation as code in six libraries. */
export function ConvertText() {
  const t = useT();
  const model = useConvertModel();
  return (
    <div className="explanation">
      <p>
        <Prose text={t('convert.try')} />
      </p>
      <p>
        <Prose text={t('convert.order')} />
      </p>
      <p>
        <Prose text={t('convert.sign')} />
      </p>
      <h3>{t('convert.code.title')}</h3>
      <p className="hint">{t('convert.code.hint')}</p>
      {model?.snippets.map((snippet) => (
        <CodeSnippetBlock key={snippet.library} snippet={snippet} />
      ))}
    </div>
  );
}
